# Each class of bad input exits 2 with a message naming the key, and leaves
# the output folder as it was.
source "$(dirname "$0")/common.sh"
printf '[flow]\nre_taux = 10.0\n' > "$WORK/unknown.toml"
expect_bad "unknown key" "flow.re_taux" "$WORK/unknown.toml"
printf '[flow.grid]\nnx = "many"\n' > "$WORK/type.toml"
expect_bad "wrong type" "flow.grid.nx" "$WORK/type.toml"
expect_bad "out of range" "flow.time.cfl" "$CASE" --set flow.time.cfl=9.0
expect_bad "bad choice" "flow.pressure.solver" "$CASE" --set flow.pressure.solver=magic
expect_bad "missing case file" "not found" "$WORK/none.toml"
expect_bad "missing restart" "run.restart" "$CASE" --set 'run.restart="/nonexistent.h5"'
printf '[flow\n' > "$WORK/syntax.toml"
expect_bad "syntax error" "not valid TOML" "$WORK/syntax.toml"
expect_bad "odd nx" "flow.grid.nx" "$CASE" --set flow.grid.nx=15
expect_bad "folder as case" "not a case file" "$SRC/cases"
expect_bad "device as case" "not a case file" /dev/null
: > "$WORK/empty.toml"
expect_bad "empty case" "sets nothing" "$WORK/empty.toml"
expect_bad "name leaving output/" "case.name" "$CASE" --set 'case.name="../escape"'
expect_bad "very long name" "case.name" "$CASE" --set "case.name=\"$(printf 'n%.0s' {1..300})\""
expect_bad "--set is blamed" "--set flow.time.cfl: key" "$CASE" --set 'flow.time.cfl = 9.0'
expect_bad "folder as restart" "not a checkpoint file" "$CASE" --set 'run.restart="/tmp"'
expect_bad "PETSc options, fft solver" "does not use PETSc" "$CASE" -ksp_type cg
expect_bad "unused PETSc option" "-ksp_rtoll" "$CASE" "${SMALL[@]}" \
  --set flow.pressure.solver=petsc -ksp_rtoll 1e-9
expect_bad "bad PETSc type" "flow.pressure.petsc_options" "$CASE" "${SMALL[@]}" \
  --set flow.pressure.solver=petsc --set 'flow.pressure.petsc_options="-pc_type nonsense"'
# $PETSC_OPTIONS wins over the case's options (the case says -ksp_type cg).
PETSC_OPTIONS="-ksp_type nonsense" expect_bad "\$PETSC_OPTIONS over the case" "PETSC_OPTIONS" \
  "$CASE" "${SMALL[@]}" --set flow.pressure.solver=petsc
# An option with its value (-ksp_type cg) is taken; the case's options lose to it.
"$SALTO" run "$CASE" -o "$WORK/petsc_cli" "${SMALL[@]}" --set run.steps=2 \
  --set flow.pressure.solver=petsc -ksp_type cg -ksp_rtol 1e-9 || fail "PETSc option with a value refused"
# Places that are not output folders, found before the run.
for bad_out in /proc/salto_out "$OUT/sentinel/sub" ""; do
  set +e
  msg=$("$SALTO" run "$CASE" -o "$bad_out" "${SMALL[@]}" --set run.steps=100000 2>&1)
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "output '$bad_out': exit $rc, expected 2 ($msg)"
  echo "ok: output '$bad_out' -> $msg"
done
set +e
msg=$("$SALTO" sweep "$SRC/cases/saltation_validation.toml" -j 0 2>&1)
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "1 to 256" <<<"$msg" || fail "-j 0: exit $rc ($msg)"
# Scenes larger than the machine are refused before anything is allocated.
expect_bad "16384^3 cells" "GiB" "$CASE" --set flow.grid.nx=16384 --set flow.grid.ny=16384 \
  --set flow.grid.nz=16384 --set flow.grid.first_cell_dy_plus=0.0
expect_bad "1e8 grains" "GiB" "$SRC/cases/saltation_validation.toml" --set particles.count=100000000 \
  --set particles.lx=1e6 --set particles.lz=1e6
expect_bad "grains past the bed's room" "particles.count" "$SRC/cases/saltation_validation.toml" \
  --set particles.count=10000 --set particles.lx=1.0 --set particles.lz=1.0
# check is as strong as run and sweep: a sweep value out of range is refused.
printf '[flow.time]\ncfl = 1.0\n[sweep]\n"flow.time.cfl" = [1.0, 9.0]\n' > "$WORK/sweep_bad.toml"
set +e; msg=$("$SALTO" check "$WORK/sweep_bad.toml" 2>&1); rc=$?; set -e
[ $rc -eq 2 ] && grep -q "flow.time.cfl = 9.0" <<<"$msg" || fail "check of a bad sweep: exit $rc ($msg)"
expect_bad "dy+ above uniform" "first_cell_dy_plus" "$CASE" --set flow.grid.first_cell_dy_plus=1e6
# A restart onto another box is refused.
"$SALTO" run "$CASE" -o "$WORK/box" "${SMALL[@]}" --set run.steps=1
expect_bad "restart onto another lx" "flow.grid.lx" "$CASE" "${SMALL[@]}" --set flow.grid.lx=3.0 \
  --set "run.restart=\"$WORK/box/checkpoint.h5\""
# A checkpoint holding a NaN is refused at the door, as a restart and as a state,
# naming the file and the dataset (exit 2), not taken up to fail at exit 3.
/usr/bin/python3 - "$WORK/box/checkpoint.h5" "$WORK/nan.h5" <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f["u"][1, 2, 3] = float("nan")
PY
expect_bad "NaN in a restart" "$WORK/nan.h5: dataset 'u' holds 1 non-finite" "$CASE" "${SMALL[@]}" \
  --set "run.restart=\"$WORK/nan.h5\""
expect_bad "NaN in a state" "$WORK/nan.h5: dataset 'u' holds 1 non-finite" "$CASE" "${SMALL[@]}" \
  --set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/nan.h5\""
# A state carried onto another grid: the file must be given, exist and be of the same box;
# it and run.restart exclude each other. Onto a finer grid it runs, at the state's time.
expect_bad "state without file" "flow.init.file" "$CASE" --set 'flow.init.type="state"'
expect_bad "missing state file" "flow.init.file" "$CASE" --set 'flow.init.type="state"' \
  --set 'flow.init.file="/nonexistent.h5"'
expect_bad "state and restart" "run.restart" "$CASE" "${SMALL[@]}" --set 'flow.init.type="state"' \
  --set "flow.init.file=\"$WORK/box/checkpoint.h5\"" --set "run.restart=\"$WORK/box/checkpoint.h5\""
expect_bad "state from another box" "same box" "$CASE" "${SMALL[@]}" --set flow.grid.lx=3.0 \
  --set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/box/checkpoint.h5\""
expect_bad "state from a case file" "not" "$CASE" "${SMALL[@]}" --set 'flow.init.type="state"' \
  --set "flow.init.file=\"$CASE\""
"$SALTO" run "$CASE" -o "$WORK/finer" "${SMALL[@]}" --set run.steps=2 --set flow.grid.nx=24 \
  --set flow.grid.nz=16 --set 'flow.init.type="state"' \
  --set "flow.init.file=\"$WORK/box/checkpoint.h5\"" -q
t_box=$(grep -o '"time": [0-9][0-9.e+-]*' "$WORK/box/summary.json" | head -1 | cut -d' ' -f2)
t_fine=$(grep -o '"time": [0-9][0-9.e+-]*' "$WORK/finer/summary.json" | head -1 | cut -d' ' -f2)
awk -v a="$t_box" -v b="$t_fine" 'BEGIN { exit !(b > a) }' ||
  fail "a run from a carried state did not continue in time ($t_box -> $t_fine)"
# A grain-only scene does not build (or check) the LES grid it does not use.
"$SALTO" check "$SRC/cases/saltation_validation.toml" --set flow.re_tau=5.0 | grep -q "loglaw flow" ||
  fail "a log-law scene was refused for its unused grid"
# check validates without writing anything
"$SALTO" check "$CASE" | grep -q ok || fail "check rejected a good case"
set +e; "$SALTO" check "$WORK/unknown.toml" >/dev/null 2>&1; rc=$?; set -e
[ $rc -eq 2 ] || fail "check of a bad case exited $rc"
echo "test_bad_input: every check passed"
