# 2N steps equal N steps, a restart from the checkpoint, and N more steps,
# on 1 and on 2 ranks.
source "$(dirname "$0")/common.sh"
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/full$np" "${SMALL[@]}" --set run.steps=20
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/half$np" "${SMALL[@]}" --set run.steps=10
  $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/rest$np" "${SMALL[@]}" --set run.steps=10 \
    --set "run.restart=\"$WORK/half$np/checkpoint.h5\""
  "$COMPARE" "$WORK/full$np/checkpoint.h5" "$WORK/rest$np/checkpoint.h5" 1e-13 ||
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
echo "1 passed, 0 failed"
