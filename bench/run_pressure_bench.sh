#!/bin/bash
# The pressure solvers on the thesis grid (cases/channel590.toml, 120 x 110 x
# 100, Re_tau = 590) from a developed state carried onto it: fft against petsc
# with its x-z multigrid at several rtol and with GAMG, STEPS steps at a fixed
# dt each, on 1 and 2 ranks (RANK_COUNTS), REPEATS times interleaved (the
# fastest repeat is kept: this VM's timings wander by 10-15 %). Prints and
# writes OUT/pressure_bench.{csv,md}: ns/cell/step of the whole flow step, the
# ratio to fft on the same ranks, CG iterations of the last solve and the
# largest divergence the step leaves (u_tau/h).
#   bash bench/run_pressure_bench.sh   (environment: SALTO, FLOW_STATE, STEPS, REPEATS,
#                                       RANK_COUNTS, OUT, RTOLS)
set -euo pipefail
SALTO=${SALTO:-build/salto}
FLOW_STATE=${FLOW_STATE:-output/channel590_develop/checkpoint.h5}
STEPS=${STEPS:-8}
REPEATS=${REPEATS:-2}
RANK_COUNTS=${RANK_COUNTS:-"1 2"}
RTOLS=${RTOLS:-"1e-4 1e-6 1e-8 1e-10"}
OUT=${OUT:-output/pressure_bench}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ -f "$FLOW_STATE" ] || bash studies/develop_state.sh cases/channel590.toml "$FLOW_STATE"
mkdir -p "$OUT"
machine="$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "machine: $machine" | tee "$OUT/machine.txt"
# label|petsc options ("" for fft)
configs=("fft|")
for rtol in $RTOLS; do configs+=("multigrid $rtol|-ksp_type cg -ksp_rtol $rtol"); done
configs+=("GAMG 1e-6|-ksp_type cg -pc_type gamg -ksp_rtol 1e-6")
for rep in $(seq "$REPEATS"); do
  for n in $RANK_COUNTS; do
    for c in "${configs[@]}"; do
      label=${c%%|*} options=${c#*|}
      dir="$OUT/runs/np${n}_${label// /_}_$rep"
      solver=(--set 'flow.pressure.solver="fft"')
      [ -n "$options" ] && solver=(--set 'flow.pressure.solver="petsc"'
        --set "flow.pressure.petsc_options=\"$options\"")
      echo "pressure bench: $n rank(s), $label, repeat $rep"
      mpirun --oversubscribe -np "$n" "$SALTO" run cases/channel590.toml -o "$dir" -q \
        --set 'flow.init.type="state"' --set "flow.init.file=\"$FLOW_STATE\"" \
        --set run.steps="$STEPS" --set flow.time.fixed_dt=6e-4 --set run.write_fields=false \
        --set run.checkpoint_interval=0 --set 'flow.driving.mode="flow_rate"' "${solver[@]}"
    done
  done
done
/usr/bin/python3 tools/bench_tables.py pressure "$OUT" "$machine"
