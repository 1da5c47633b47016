# A run stopped and continued from its checkpoint gives the same results as
# the same run uninterrupted, bit for bit on the same ranks (same_results.py:
# jumps, dispersion, trajectories, history, profiles, summary results): a
# live LES with two grain groups (one free, one colliding with two-way
# coupling), a log-law run with collisions and a replay, on 1 and 2 ranks.
# On another rank count a run continues (statistically the same run); a
# restart that changes the computation is refused naming the key. (A run
# killed with -9 ten times: tests/stability/test_killed_ten_times.sh.)
source "$(dirname "$0")/common.sh"
SAME="/usr/bin/python3 $SRC/tests/integration/same_results.py"
# The same run whole ($WORK/NAME_whole) and stopped by STOP, then continued
# from its checkpoint ($WORK/NAME_cont): same_results.py must find them equal.
# Usage: stopped_and_continued NP CASE NAME "STOP KEYS" ARGS...
stopped_and_continued() {
  local np=$1 case=$2 name=$3 stop
  read -r -a stop <<<"$4"
  shift 4
  $MPIRUN -np "$np" "$SALTO" run "$case" -o "$WORK/${name}_whole" "$@"
  $MPIRUN -np "$np" "$SALTO" run "$case" -o "$WORK/${name}_cont" "$@" "${stop[@]}"
  $MPIRUN -np "$np" "$SALTO" run "$case" -o "$WORK/${name}_cont" "$@" \
    --set "run.restart=\"$WORK/${name}_cont/checkpoint.h5\""
  $SAME "$WORK/${name}_whole" "$WORK/${name}_cont" || fail "$name: stopped and continued differs"
}
SCENE=$SRC/cases/hard/two_groups_stopped.toml
LES=(-q)
for np in 1 2; do
  stopped_and_continued $np "$SCENE" les$np "--set run.steps=20" -q --set run.end_time=0.08
  "$COMPARE" "$WORK/les${np}_whole/checkpoint.h5" "$WORK/les${np}_cont/checkpoint.h5" 0 ||
    fail "continued LES flow on $np rank(s) is not bit-identical"
done
jumps=$(($(wc -l < "$WORK/les1_whole/groups/dense/jumps.csv") - 1))
[ "$jumps" -gt 5 ] || fail "only $jumps jumps in the dense group: too few to compare"
# On another rank count: the run goes on with every grain and every jump kept.
$MPIRUN -np 2 "$SALTO" run "$SCENE" -o "$WORK/les1_cont" "${LES[@]}" --set run.steps=10 \
  --set "run.restart=\"$WORK/les1_cont/checkpoint.h5\""
/usr/bin/python3 - "$WORK/les1_whole" "$WORK/les1_cont" <<'PY' || fail "1 -> 2 ranks lost grains or jumps"
import json, sys
a, b = (json.load(open(f"{d}/summary.json")) for d in sys.argv[1:])
for name in ("free", "dense"):
    ga, gb = a["groups"][name], b["groups"][name]
    assert gb["count"] == ga["count"], (name, ga["count"], gb["count"])
    assert gb["jumps_total"] >= ga["jumps_total"], (name, ga["jumps_total"], gb["jumps_total"])
    assert gb["bed_impacts"] >= ga["bed_impacts"], name
assert b["flow"]["steps"] == a["flow"]["steps"] + 10
PY

# A log-law run with collisions, and a replay of a stored LES.
LOGLAW=(-q --set particles.count=300 --set particles.end_time=12 --set particles.trace_count=3)
STORE=(--set flow.grid.nx=16 --set flow.grid.ny=24 --set flow.grid.nz=16 --set flow.time.fixed_dt=0.002
       --set run.write_fields=false -q)
"$SALTO" run "$CASE" -o "$WORK/stored" "${STORE[@]}" --set run.steps=20 --set run.snapshot_interval=4
REPLAY=("${STORE[@]}" --set flow.mode=replay --set "flow.replay.file=\"$WORK/stored/snapshots.h5\""
        --set particles.count=40 --set particles.collisions=true --set particles.end_time=30
        --set particles.trace_count=2 --set particles.tau_ratio=2.0 --set particles.rp=73.0
        --set particles.dt=0.01)
for np in 1 2; do
  stopped_and_continued $np "$SRC/cases/saltation_concentration.toml" log$np \
    "--set run.steps=250 --set run.checkpoint_interval=100" "${LOGLAW[@]}"
  stopped_and_continued $np "$CASE" replay$np "--set run.steps=1200 --set run.checkpoint_interval=2" \
    "${REPLAY[@]}"
done
grep -q '"particle_collisions": [1-9]' "$WORK/log1_whole/summary.json" ||
  fail "the log-law run had no grain collisions: the test would not see them"

# A checkpoint written before a key existed (its record lacks it) continues
# while the case leaves that key at its default.
cp "$WORK/les1_whole/checkpoint.h5" "$WORK/older.h5"
/usr/bin/python3 - "$WORK/older.h5" <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    text = bytes(int(c) for c in f["run/case"][()]).decode()
    kept = [l for l in text.splitlines() if not l.startswith("checkpoint_wall_interval")]
    assert len(kept) == len(text.splitlines()) - 1, "the record had no checkpoint_wall_interval"
    del f["run/case"]
    f["run/case"] = np.array([float(b) for b in "\n".join(kept).encode()])
PY
"$SALTO" run "$SCENE" -o "$WORK/les1_whole" "${LES[@]}" --set run.steps=2 \
  --set "run.restart=\"$WORK/older.h5\"" || fail "a checkpoint older than a key is not continued"

# A restart continues the same computation: another model, seed or group set
# is refused before anything is written, naming the key and the way to start
# a new run from the stored flow instead.
expect_bad "restart with another SGS model" "flow.sgs.model" "$SCENE" "${LES[@]}" \
  --set 'flow.sgs.model="wale"' --set "run.restart=\"$WORK/les1_whole/checkpoint.h5\""
expect_bad "restart with another seed" "run.seed" "$SCENE" "${LES[@]}" \
  --set run.seed=7 --set "run.restart=\"$WORK/les1_whole/checkpoint.h5\""
expect_bad "restart of a grain run without its groups" "flow.init.type = \"state\"" "$CASE" \
  "${LES[@]}" --set "run.restart=\"$WORK/les1_whole/checkpoint.h5\""
# The thesis scene at reduced size (20 groups, 45,000 grains, adaptive steps at
# CFL 2, 2 ranks): 60 steps in one run, and 30 continued for 30 more. The first
# part ends by its step count: one ended by an earlier run.end_time would land
# its last step on that time, and so not be the same computation.
THESIS=(-q --set flow.grid.nx=48 --set flow.grid.ny=40 --set flow.grid.nz=40
        --set run.checkpoint_interval=0 --set run.end_time=0.3)
stopped_and_continued 2 "$SRC/cases/thesis.toml" thesis "--set run.steps=30" "${THESIS[@]}"
grep -q '"steps": 60' "$WORK/thesis_whole/summary.json" || fail "the reduced thesis run is not 60 steps"
echo "test_restart_whole_run: every check passed"
