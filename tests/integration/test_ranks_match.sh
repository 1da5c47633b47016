# The same steps of a turbulent case on 1 and on 2 ranks agree to 1e-10,
# for both pressure solvers.
source "$(dirname "$0")/common.sh"
for solver in fft petsc; do
  for np in 1 2; do
    $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/$solver$np" "${SMALL[@]}" \
      --set run.steps=20 --set flow.pressure.solver=$solver
  done
  echo "solver $solver: 1 rank vs 2 ranks"
  "$COMPARE" "$WORK/${solver}1/checkpoint.h5" "$WORK/${solver}2/checkpoint.h5" 1e-10 ||
    fail "$solver differs between 1 and 2 ranks"
done
echo "fft vs petsc (PETSc tolerance 1e-12)"
"$COMPARE" "$WORK/fft1/checkpoint.h5" "$WORK/petsc1/checkpoint.h5" 1e-8 ||
  fail "fft and petsc runs differ beyond the solver tolerance"
echo "1 passed, 0 failed"
