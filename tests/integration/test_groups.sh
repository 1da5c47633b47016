# Grain groups ([[particles.group]]): one LES carries every group, and a group
# in a multi-group run gives the same jumps and dispersion files as the same
# group alone (same seed), live on 1 and 2 ranks and in a replay; a sweep of
# particle keys over a one-way LES runs as one LES with a group per
# combination and matches the separate runs; bad groups are refused (exit 2).
source "$(dirname "$0")/common.sh"
QS=$SRC/cases/quickstart.toml
GRID=(--set flow.grid.nx=16 --set flow.grid.ny=24 --set flow.grid.nz=16 --set flow.time.fixed_dt=0.004
      --set run.write_fields=false --set flow.stats.start_time=0.0
      --set particles.dt=0.01 --set particles.seed_height=3.0 --set particles.release_time=0.0
      --set run.steps=150)
cp "$QS" "$WORK/groups.toml"
cat >> "$WORK/groups.toml" <<'TOML'

[[particles.group]]
name = "a"
count = 40
seed = 3

[[particles.group]]
name = "b"
count = 20
tau_ratio = 2.5
forces = ["weight", "drag", "basset"]
collisions = false
seed = 5
stats = { discard_jumps = 2 }
TOML
ALONE_A=(--set particles.count=40 --set particles.seed=3)
ALONE_B=(--set particles.count=20 --set particles.seed=5 --set particles.tau_ratio=2.5
         --set 'particles.forces=["weight", "drag", "basset"]' --set particles.collisions=false
         --set particles.stats.discard_jumps=2)
same() { # $1 group folder, $2 alone folder, $3 what
  for f in jumps.csv dispersion.csv; do
    cmp "$1/$f" "$2/$f" || fail "$3: $f of the group differs from the group alone"
  done
  echo "ok: $3: $(($(wc -l < "$2/jumps.csv") - 1)) identical jumps"
}
"$SALTO" run -q "$WORK/groups.toml" -o "$WORK/live" "${GRID[@]}" --set run.snapshot_interval=1
"$SALTO" run -q "$QS" -o "$WORK/alone_a" "${GRID[@]}" "${ALONE_A[@]}"
"$SALTO" run -q "$QS" -o "$WORK/alone_b" "${GRID[@]}" "${ALONE_B[@]}"
same "$WORK/live/groups/a" "$WORK/alone_a" "live, group a"
same "$WORK/live/groups/b" "$WORK/alone_b" "live, group b"
/usr/bin/python3 - "$WORK/live" <<'PY' || fail "summary.json does not list the groups"
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
assert sorted(s["groups"]) == ["a", "b"], s.keys()
assert s["groups"]["b"]["folder"] == "groups/b"
g = json.load(open(sys.argv[1] + "/groups/b/summary.json"))
assert g["case"]["particles"]["tau_ratio"] == 2.5 and g["case"]["particles"]["count"] == 20
print("ok: summary.json lists groups a and b; groups/b/summary.json holds b's keys")
PY
# 2 ranks: the group against itself alone on 2 ranks.
$MPIRUN -np 2 "$SALTO" run -q -q "$WORK/groups.toml" -o "$WORK/live2" "${GRID[@]}"
$MPIRUN -np 2 "$SALTO" run -q -q "$QS" -o "$WORK/alone2_a" "${GRID[@]}" "${ALONE_A[@]}"
same "$WORK/live2/groups/a" "$WORK/alone2_a" "live on 2 ranks, group a"
# Replay of the stored flow: groups share the snapshots.
REPLAY=(--set flow.mode=replay --set "flow.replay.file=\"$WORK/live/snapshots.h5\""
        --set particles.end_time=100)
"$SALTO" run -q "$WORK/groups.toml" -o "$WORK/replay" "${GRID[@]}" "${REPLAY[@]}"
"$SALTO" run -q "$QS" -o "$WORK/replay_b" "${GRID[@]}" "${REPLAY[@]}" "${ALONE_B[@]}"
same "$WORK/replay/groups/b" "$WORK/replay_b" "replay, group b"
# A sweep of particle keys over the one-way LES: one run, a group each.
cp "$QS" "$WORK/sweep.toml"
printf '\n[sweep]\n"particles.tau_ratio" = [1.8, 2.5]\n"particles.collisions" = [true, false]\n' \
  >> "$WORK/sweep.toml"
"$SALTO" sweep "$WORK/sweep.toml" -o "$WORK/sw" "${GRID[@]}" --set particles.count=30 2> "$WORK/sw.log"
grep -q "one run with a grain group each" "$WORK/sw.log" || fail "the sweep did not run as groups"
"$SALTO" sweep "$WORK/sweep.toml" -o "$WORK/sws" "${GRID[@]}" --set particles.count=30 \
  --separate -j 2 2> /dev/null
for i in 0 1 2 3; do
  same "$WORK/sw/groups/run_00$i" "$WORK/sws/run_00$i" "sweep as groups, combination $i"
done
[ "$(grep -c ',0$' "$WORK/sw/results.csv")" -eq 4 ] || fail "results.csv: $(cat "$WORK/sw/results.csv")"
grep -q "groups/run_003" "$WORK/sw/results.csv" || fail "results.csv does not name the groups"
# Bad groups: exit 2, naming the group.
bad() { # $1 expected text, $2 group table
  cp "$QS" "$WORK/bad.toml"
  printf '\n%s\n' "$2" >> "$WORK/bad.toml"
  set +e
  msg=$("$SALTO" check "$WORK/bad.toml" 2>&1)
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "bad group ($2): exit $rc, expected 2 ($msg)"
  grep -q "$1" <<< "$msg" || fail "bad group ($2): message lacks '$1': $msg"
  echo "ok: refused: $msg"
}
bad "has no name" $'[[particles.group]]\ncount = 3'
bad "unknown key 'tau'" $'[[particles.group]]\nname = "x"\ntau = 3'
bad "taken already" $'[[particles.group]]\nname = "x"\n[[particles.group]]\nname = "x"'
bad "particles.count" $'[[particles.group]]\nname = "x"\ncount = -1'
bad "a group needs grains" $'[[particles.group]]\nname = "x"\ncount = 0'
bad "expected at most 100" $'[[particles.group]]\nname = "../x"'
echo "test_groups: every check passed"
