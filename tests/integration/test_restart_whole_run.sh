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
SCENE=$SRC/cases/hard/two_groups_stopped.toml
LES=(-q)
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$SCENE" -o "$WORK/les_full$np" "${LES[@]}" --set run.steps=40
  $MPIRUN -np $np "$SALTO" run "$SCENE" -o "$WORK/les_cont$np" "${LES[@]}" --set run.steps=20
  $MPIRUN -np $np "$SALTO" run "$SCENE" -o "$WORK/les_cont$np" "${LES[@]}" --set run.steps=20 \
    --set "run.restart=\"$WORK/les_cont$np/checkpoint.h5\""
  $SAME "$WORK/les_full$np" "$WORK/les_cont$np" || fail "continued LES with groups on $np rank(s)"
  "$COMPARE" "$WORK/les_full$np/checkpoint.h5" "$WORK/les_cont$np/checkpoint.h5" 0 ||
    fail "continued LES flow on $np rank(s) is not bit-identical"
done
jumps=$(($(wc -l < "$WORK/les_full1/groups/dense/jumps.csv") - 1))
[ "$jumps" -gt 5 ] || fail "only $jumps jumps in the dense group: too few to compare"
# On another rank count: the run goes on with every grain and every jump kept.
$MPIRUN -np 2 "$SALTO" run "$SCENE" -o "$WORK/les_cont1" "${LES[@]}" --set run.steps=10 \
  --set "run.restart=\"$WORK/les_cont1/checkpoint.h5\""
/usr/bin/python3 - "$WORK/les_full1" "$WORK/les_cont1" <<'PY' || fail "1 -> 2 ranks lost grains or jumps"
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
  C=$SRC/cases/saltation_concentration.toml
  $MPIRUN -np $np "$SALTO" run "$C" -o "$WORK/log_full$np" "${LOGLAW[@]}"
  $MPIRUN -np $np "$SALTO" run "$C" -o "$WORK/log_cont$np" "${LOGLAW[@]}" --set run.steps=250 \
    --set run.checkpoint_interval=100
  $MPIRUN -np $np "$SALTO" run "$C" -o "$WORK/log_cont$np" "${LOGLAW[@]}" \
    --set "run.restart=\"$WORK/log_cont$np/checkpoint.h5\""
  $SAME "$WORK/log_full$np" "$WORK/log_cont$np" || fail "continued log-law run on $np rank(s)"
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/rep_full$np" "${REPLAY[@]}"
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/rep_cont$np" "${REPLAY[@]}" --set run.steps=1200 \
    --set run.checkpoint_interval=2
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/rep_cont$np" "${REPLAY[@]}" \
    --set "run.restart=\"$WORK/rep_cont$np/checkpoint.h5\""
  $SAME "$WORK/rep_full$np" "$WORK/rep_cont$np" || fail "continued replay on $np rank(s)"
done
grep -q '"particle_collisions": [1-9]' "$WORK/log_full1/summary.json" ||
  fail "the log-law run had no grain collisions: the test would not see them"

# A restart continues the same computation: another model, seed or group set
# is refused before anything is written, naming the key and the way to start
# a new run from the stored flow instead.
expect_bad "restart with another SGS model" "flow.sgs.model" "$SCENE" "${LES[@]}" \
  --set 'flow.sgs.model="wale"' --set "run.restart=\"$WORK/les_full1/checkpoint.h5\""
expect_bad "restart with another seed" "run.seed" "$SCENE" "${LES[@]}" \
  --set run.seed=7 --set "run.restart=\"$WORK/les_full1/checkpoint.h5\""
expect_bad "restart of a grain run without its groups" "flow.init.type = \"state\"" "$CASE" \
  "${LES[@]}" --set "run.restart=\"$WORK/les_full1/checkpoint.h5\""
# The thesis scene at reduced size (20 groups, 45,000 grains, adaptive steps at
# CFL 2, 2 ranks): 60 steps in one run, and 30 continued for 30 more. The first
# part ends by its step count: one ended by an earlier run.end_time would land
# its last step on that time, and so not be the same computation.
THESIS=(-q --set flow.grid.nx=48 --set flow.grid.ny=40 --set flow.grid.nz=40
        --set run.checkpoint_interval=0 --set run.end_time=0.3)
$MPIRUN -np 2 "$SALTO" run "$SRC/cases/thesis.toml" -o "$WORK/thesis_one" "${THESIS[@]}"
$MPIRUN -np 2 "$SALTO" run "$SRC/cases/thesis.toml" -o "$WORK/thesis_two" "${THESIS[@]}" \
  --set run.steps=30
$MPIRUN -np 2 "$SALTO" run "$SRC/cases/thesis.toml" -o "$WORK/thesis_two" "${THESIS[@]}" \
  --set "run.restart=\"$WORK/thesis_two/checkpoint.h5\""
grep -q '"steps": 60' "$WORK/thesis_one/summary.json" || fail "the reduced thesis run is not 60 steps"
$SAME "$WORK/thesis_one" "$WORK/thesis_two" || fail "the thesis scene stopped and continued differs"

echo "1 passed, 0 failed"
