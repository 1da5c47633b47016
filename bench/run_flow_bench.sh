#!/usr/bin/env bash
# Flow solver cost on the thesis grid (120 x 110 x 100, Re_tau = 590):
# ns per cell per RK3 step and the split by phase, for fft and petsc on 1 and
# 2 MPI ranks. Usage: bench/run_flow_bench.sh [STEPS]   (from the repository root)
set -euo pipefail
steps=${1:-20}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo
echo "| solver | ranks | ns/cell/step | phases (ns/cell/step) |"
echo "|---|---|---|---|"
for solver in fft petsc; do
  for np in 1 2; do
    mpirun --oversubscribe --allow-run-as-root -np $np build/salto run cases/channel590.toml \
      -o "$out/$solver$np" -q --set run.steps=$steps --set run.write_fields=false \
      --set flow.pressure.solver=$solver
    /usr/bin/python3 tools/bench_tables.py flow "$out/$solver$np/summary.json" $solver $np
  done
done
echo
echo "| sgs model (fft, 1 rank) | ns/cell/step | sgs_viscosity phase (ns/cell/step) |"
echo "|---|---|---|"
for model in none smagorinsky wale; do
  build/salto run cases/channel590.toml -o "$out/sgs_$model" -q --set run.steps=$steps \
    --set run.write_fields=false --set "flow.sgs.model=\"$model\""
  /usr/bin/python3 tools/bench_tables.py sgs "$out/sgs_$model/summary.json" $model
done
