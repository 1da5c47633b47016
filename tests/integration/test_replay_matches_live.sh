# Grains in the live LES, and the same grains in a replay of the snapshots
# that run stored every step, follow the same paths (identical jumps and
# dispersion files); the live coupled run works on 2 ranks too.
source "$(dirname "$0")/common.sh"
QS=$SRC/cases/quickstart.toml
GRID=(--set flow.grid.nx=16 --set flow.grid.ny=24 --set flow.grid.nz=16 --set flow.time.fixed_dt=0.004
      --set run.write_fields=false --set flow.stats.start_time=0.0 -q
      --set particles.count=40 --set particles.dt=0.01 --set particles.seed_height=3.0
      --set particles.release_time=0.0 --set particles.collisions=true)
"$SALTO" run "$QS" -o "$WORK/live" "${GRID[@]}" --set run.steps=150 --set run.snapshot_interval=1
t_end=$(/usr/bin/python3 -c "import json,sys; print(repr(json.load(open(sys.argv[1]))['particles']['time']))" "$WORK/live/summary.json")
jumps=$(($(wc -l < "$WORK/live/jumps.csv") - 1))
[ "$jumps" -gt 20 ] || fail "only $jumps jumps in the live run: too short to compare"
"$SALTO" run "$QS" -o "$WORK/replay" "${GRID[@]}" --set flow.mode=replay \
  --set "flow.replay.file=\"$WORK/live/snapshots.h5\"" --set particles.end_time=$t_end
grep -q momentum_terms "$WORK/replay/summary.json" && fail "the replay built the LES"
cmp "$WORK/live/jumps.csv" "$WORK/replay/jumps.csv" || fail "replay jumps differ from the live run"
cmp "$WORK/live/dispersion.csv" "$WORK/replay/dispersion.csv" || fail "replay dispersion differs"
echo "live and replay: $jumps identical jumps up to t = $t_end d/u*"
# 1 and 2 ranks of the live coupled run: the flow agrees to round-off (1e-15),
# and saltation amplifies round-off (an impact moving across a step boundary
# draws other bed spheres), so the early jumps must agree closely and the
# totals statistically.
$MPIRUN -np 2 "$SALTO" run "$QS" -o "$WORK/live2" "${GRID[@]}" --set run.steps=150
/usr/bin/python3 - "$WORK/live/jumps.csv" "$WORK/live2/jumps.csv" <<'PY' || fail "2-rank coupled run differs"
import csv, sys
a = {(r[0], r[1]): r for r in list(csv.reader(open(sys.argv[1])))[1:]}
b = {(r[0], r[1]): r for r in list(csv.reader(open(sys.argv[2])))[1:]}
early = [k for k in a if float(a[k][2]) < 5.0]
worst = max(abs(float(x) - float(y)) / max(1.0, abs(float(x)))
            for k in early for x, y in zip(a[k][2:], b[k][2:]))
print(f"1 vs 2 ranks: {len(early)} jumps starting before t = 5 d/u*, largest relative difference {worst:.2e}; "
      f"jumps {len(a)} vs {len(b)}")
assert len(early) >= 10 and worst < 1e-8
assert abs(len(a) - len(b)) <= 0.1 * len(a)
PY
# Broken stored data stops a replay at once with exit 2: equal times (a zero
# period once hung at step 0), times going back, a NaN velocity.
for damage in equal backwards nan; do
  cp "$WORK/live/snapshots.h5" "$WORK/$damage.h5"
  /usr/bin/python3 - "$WORK/$damage.h5" "$damage" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    t = f["times"]
    if sys.argv[2] == "equal":
        t[...] = np.full(t.shape, t[0])
    elif sys.argv[2] == "backwards":
        t[...] = t[...][::-1]
    else:
        u = f["s000003/u"]
        a = u[...]
        a.flat[a.size // 2] = np.nan
        u[...] = a
PY
  set +e
  msg=$(timeout 60 "$SALTO" run "$QS" -o "$WORK/bad_$damage" "${GRID[@]}" --set flow.mode=replay \
    --set "flow.replay.file=\"$WORK/$damage.h5\"" --set particles.end_time=$t_end 2>&1)
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "replay of $damage snapshots: exit $rc, expected 2 ($msg)"
  echo "ok: $damage snapshots -> $msg"
done
echo "test_replay_matches_live: every check passed"
