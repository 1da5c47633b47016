#!/bin/bash
# The one recipe for a developed LES state: CASE from its initial condition
# on a grid half as fine in each direction as the thesis grid (DEVELOP_GRID,
# about 16 times cheaper per h/u_tau) for DEVELOP_TIME h/u_tau, its last state
# in CHECKPOINT. Any grid of the same box starts from it with
# flow.init.type = "state" (the small scales regrow in 1-2 h/u_tau). Used for
#   the rough thesis flow   cases/thesis_flow.toml  (make thesis, studies/thesis.sh)
#   the smooth 590 channel  cases/channel590.toml   (make developed-590, the benchmarks,
#                                                    studies/accuracy_cost.sh)
# About 6 minutes on 2 ranks of a 2-core AMD EPYC VM for the default 60 x 56 x 50, 30 h/u_tau.
#   studies/develop_state.sh CASE CHECKPOINT [--set key=value]...
# Environment: SALTO (build/salto), RANKS (2), DEVELOP_TIME (30), DEVELOP_GRID ("60 56 50").
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: studies/develop_state.sh CASE CHECKPOINT [--set key=value]..." >&2; exit 2; }
scene=$1 state=$2
shift 2
SALTO=${SALTO:-build/salto}
RANKS=${RANKS:-2}
DEVELOP_TIME=${DEVELOP_TIME:-30.0}
DEVELOP_GRID=${DEVELOP_GRID:-"60 56 50"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
read -r nx ny nz <<<"$DEVELOP_GRID"
dev_dir=$(dirname "$state")
echo "develop_state: $scene from the initial condition for $DEVELOP_TIME h/u_tau on" \
     "$nx x $ny x $nz cells into $dev_dir"
mpirun --oversubscribe -np "$RANKS" "$SALTO" run "$scene" -o "$dev_dir" \
  --set run.end_time="$DEVELOP_TIME" --set run.snapshot_interval=0 --set run.write_fields=false \
  --set flow.grid.nx="$nx" --set flow.grid.ny="$ny" --set flow.grid.nz="$nz" \
  --set flow.stats.start_time="$(awk -v t="$DEVELOP_TIME" 'BEGIN { print t / 2 }')" "$@"
[ "$dev_dir/checkpoint.h5" -ef "$state" ] || cp "$dev_dir/checkpoint.h5" "$state"
