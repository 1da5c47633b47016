#!/bin/bash
# `make thesis`: the thesis's studies at Re_tau = 590 in one command.
#  1. a developed rough-walled 590 LES: the state in THESIS_STATE when there
#     is one, else developed here from the initial condition
#     (cases/thesis_flow.toml at the flow rate of cases/thesis.toml,
#     THESIS_DEVELOP_TIME h/u_tau);
#  2. cases/thesis.toml from that state for THESIS_GRAIN_TIME h/u_tau, every
#     grain group in the one LES;
#  3. tools/thesis_report.py: figures and tables, the thesis's numbers beside.
# Each phase's wall time is printed and kept in THESIS_DIR/thesis_timing.txt.
set -euo pipefail
SALTO=${SALTO:-build/salto}
RANKS=${RANKS:-2}
THESIS_DIR=${THESIS_DIR:-output/thesis}
THESIS_STATE=${THESIS_STATE:-output/thesis_develop/checkpoint.h5}
THESIS_DEVELOP_TIME=${THESIS_DEVELOP_TIME:-10.0}
THESIS_GRAIN_TIME=${THESIS_GRAIN_TIME:-5.0}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
MPIRUN=(mpirun --oversubscribe -np "$RANKS")
start=$(date +%s)
timing=()
if [ ! -f "$THESIS_STATE" ]; then
  echo "thesis: no developed state at $THESIS_STATE: developing the rough 590 LES from the" \
       "initial condition for $THESIS_DEVELOP_TIME h/u_tau"
  dev_dir=$(dirname "$THESIS_STATE")
  u_bulk=$(sed -n 's/^u_bulk *= *\([0-9.]*\).*/\1/p' cases/thesis.toml | head -1)
  "${MPIRUN[@]}" "$SALTO" run cases/thesis_flow.toml -o "$dev_dir" \
    --set run.end_time="$THESIS_DEVELOP_TIME" --set run.snapshot_interval=0 \
    --set run.write_fields=false --set 'flow.driving.mode="flow_rate"' \
    --set flow.driving.u_bulk="$u_bulk"
  [ "$dev_dir/checkpoint.h5" = "$THESIS_STATE" ] || cp "$dev_dir/checkpoint.h5" "$THESIS_STATE"
  timing+=("develop from the initial condition: $(( $(date +%s) - start )) s")
else
  echo "thesis: starting from the developed state $THESIS_STATE"
fi
t0=$(/usr/bin/python3 -c "import h5py, sys; print(float(h5py.File(sys.argv[1], 'r')['time'][()]))" \
  "$THESIS_STATE")
t_end=$(/usr/bin/python3 -c "print($t0 + $THESIS_GRAIN_TIME)")
echo "thesis: every group in the live LES from t = $t0 to $t_end h/u_tau"
grains=$(date +%s)
"${MPIRUN[@]}" "$SALTO" run cases/thesis.toml -o "$THESIS_DIR" \
  --set "run.restart=\"$THESIS_STATE\"" --set run.end_time="$t_end" \
  --set flow.stats.start_time="$t0"
timing+=("grains in the live LES ($THESIS_GRAIN_TIME h/u_tau): $(( $(date +%s) - grains )) s")
/usr/bin/python3 tools/thesis_report.py "$THESIS_DIR"
timing+=("total: $(( $(date +%s) - start )) s on $RANKS rank(s)")
printf '%s\n' "${timing[@]}" | tee "$THESIS_DIR/thesis_timing.txt"
