# The same steps of a turbulent case on 1 and on 2 ranks agree to 1e-10,
# for both pressure solvers and for the high-order x-z schemes, these with
# two-way coupled grains in the flow too, and for the dynamic model and WALE
# on the spectral scheme.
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
for scheme in spectral compact6; do
  for np in 1 2; do
    $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/$scheme$np" "${SMALL[@]}" \
      --set run.steps=20 --set "flow.scheme=\"$scheme\"" --set particles.count=200 \
      --set particles.two_way=true
  done
  echo "scheme $scheme with two-way grains: 1 rank vs 2 ranks"
  "$COMPARE" "$WORK/${scheme}1/checkpoint.h5" "$WORK/${scheme}2/checkpoint.h5" 1e-10 ||
    fail "$scheme differs between 1 and 2 ranks"
  grep -q '"scheme": "'$scheme'"' "$WORK/${scheme}1/summary.json" || fail "summary lacks the scheme"
done
# The dynamic model and WALE on the spectral scheme's derivatives.
for model in dynamic wale; do
  for np in 1 2; do
    $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/$model$np" "${SMALL[@]}" --set run.steps=20 \
      --set 'flow.scheme="spectral"' --set "flow.sgs.model=\"$model\""
  done
  echo "spectral with $model: 1 rank vs 2 ranks"
  "$COMPARE" "$WORK/${model}1/checkpoint.h5" "$WORK/${model}2/checkpoint.h5" 1e-10 ||
    fail "spectral with $model differs between 1 and 2 ranks"
done
echo "test_ranks_match: every check passed"
