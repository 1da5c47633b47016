#!/usr/bin/env bash
# Cost of each flow.scheme on the thesis grid (120 x 110 x 100, Re_tau = 590,
# fft; the SGS model MODEL, default smagorinsky): ns per cell per RK3 step on
# 1 and 2 MPI ranks, the mean step at the scene's CFL, and the wall seconds per
# simulated h/u_tau.
# FLOW_STATE: a developed state to start from (make developed-590 writes
# build/developed/channel590.h5); without it the initial condition, whose
# step is longer than a developed flow's.
#   [MODEL=dynamic] bench/run_scheme_bench.sh [SPAN]     (from the repository root)
# SPAN: simulated h/u_tau per run (default 0.005, about 8 steps).
set -euo pipefail
span=${1:-0.005}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
start=() t0=0
if [ -n "${FLOW_STATE:-}" ]; then
  start=(--set 'flow.init.type="state"' --set "flow.init.file=\"$FLOW_STATE\"")
  t0=$(/usr/bin/python3 -c "import h5py, sys; print(float(h5py.File(sys.argv[1])['time'][()]))" \
    "$FLOW_STATE")
fi
end=$(awk -v a="$t0" -v b="$span" 'BEGIN { printf "%.9g", a + b }')
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo
echo "| scheme | ranks | ns/cell/step | mean dt (h/u_tau) | wall s per h/u_tau | max div u | largest phases (ns/cell/step) |"
echo "|---|---|---|---|---|---|---|"
for np in 1 2; do
  for scheme in fd2 spectral compact6; do
    mpirun --oversubscribe -np $np build/salto run cases/channel590.toml -o "$out/$scheme$np" -q \
      --set run.end_time="$end" --set run.write_fields=false --set run.checkpoint_interval=0 --set "flow.scheme=\"$scheme\"" \
      --set "flow.sgs.model=\"${MODEL:-smagorinsky}\"" \
      "${start[@]}"
    /usr/bin/python3 tools/bench_tables.py scheme "$out/$scheme$np/summary.json" $scheme $np
  done
done
