# 2N steps equal N steps, a restart from the checkpoint, and N more steps,
# on 1 and on 2 ranks, with fd2 and with spectral + dynamic.
source "$(dirname "$0")/common.sh"
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/full$np" "${SMALL[@]}" --set run.steps=20
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/half$np" "${SMALL[@]}" --set run.steps=10
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/rest$np" "${SMALL[@]}" --set run.steps=10 \
    --set "run.restart=\"$WORK/half$np/checkpoint.h5\""
  "$COMPARE" "$WORK/full$np/checkpoint.h5" "$WORK/rest$np/checkpoint.h5" 0 ||
    fail "restart on $np rank(s) does not reproduce the uninterrupted run"
  grep -q '"steps": 20' "$WORK/rest$np/summary.json" || fail "restarted run did not continue the step count"
  # Continuing in the same folder appends to its history.csv (header once).
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/half$np" "${SMALL[@]}" --set run.steps=10 \
    --set run.history_interval=5 --set "run.restart=\"$WORK/half$np/checkpoint.h5\""
  rows=$(grep -c . "$WORK/full$np/history.csv")
  [ "$rows" -eq 3 ] || fail "history.csv of 20 steps at interval 10 has $rows lines, expected 3"
  [ "$(grep -c . "$WORK/half$np/history.csv")" -eq 4 ] || fail "continued history is not appended"
  grep -q "^[0-9.]*,20," "$WORK/half$np/history.csv" || fail "continued history lacks step 20"
done
# The Fourier path too: its plans and the dynamic model's C(y) come from the
# state alone, so a continued run is the run it continues.
SPEC=(--set 'flow.scheme="spectral"' --set 'flow.sgs.model="dynamic"')
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/sfull$np" "${SMALL[@]}" "${SPEC[@]}" --set run.steps=20
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/shalf$np" "${SMALL[@]}" "${SPEC[@]}" --set run.steps=10
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/srest$np" "${SMALL[@]}" "${SPEC[@]}" --set run.steps=10 \
    --set "run.restart=\"$WORK/shalf$np/checkpoint.h5\""
  "$COMPARE" "$WORK/sfull$np/checkpoint.h5" "$WORK/srest$np/checkpoint.h5" 0 ||
    fail "spectral + dynamic restart on $np rank(s) does not reproduce the uninterrupted run"
done
# A folder reused by another run holds only that run's files: no stale jumps.csv
# of an earlier grain run beside a flow-only summary.
QS=(--set flow.grid.nx=16 --set flow.grid.ny=24 --set flow.grid.nz=16 --set run.write_fields=false
    --set particles.count=10 --set particles.release_time=0.0 --set run.steps=20 -q)
"$SALTO" run "$SRC/cases/quickstart.toml" -o "$WORK/reuse" "${QS[@]}"
[ -f "$WORK/reuse/jumps.csv" ] || fail "the grain run wrote no jumps.csv: the test would see nothing"
"$SALTO" run "$CASE" -o "$WORK/reuse" "${SMALL[@]}" --set run.steps=2
[ -f "$WORK/reuse/jumps.csv" ] && fail "a stale jumps.csv stayed beside a flow-only run"
echo "test_restart: every check passed"
