#!/bin/bash
# A developed Re_tau = 590 LES from the initial condition, cheaply: CASE on a
# grid half as fine in each direction as the thesis grid (DEVELOP_GRID, about
# 16 times cheaper per h/u_tau) for DEVELOP_TIME h/u_tau, its last state in
# CHECKPOINT. Any grid of the same box starts from it with
# flow.init.type = "state" (the small scales regrow in a few h/u_tau).
#   tools/develop_590.sh CASE CHECKPOINT [--set key=value]...
# Environment: SALTO (build/salto), RANKS (2), DEVELOP_TIME (30), DEVELOP_GRID ("60 56 50").
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: tools/develop_590.sh CASE CHECKPOINT [--set key=value]..." >&2; exit 2; }
scene=$1 state=$2
shift 2
SALTO=${SALTO:-build/salto}
RANKS=${RANKS:-2}
DEVELOP_TIME=${DEVELOP_TIME:-30.0}
DEVELOP_GRID=${DEVELOP_GRID:-"60 56 50"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
read -r nx ny nz <<<"$DEVELOP_GRID"
dev_dir=$(dirname "$state")
echo "develop_590: $scene from the initial condition for $DEVELOP_TIME h/u_tau on" \
     "$nx x $ny x $nz cells into $dev_dir"
mpirun --oversubscribe -np "$RANKS" "$SALTO" run "$scene" -o "$dev_dir" \
  --set run.end_time="$DEVELOP_TIME" --set run.snapshot_interval=0 --set run.write_fields=false \
  --set flow.grid.nx="$nx" --set flow.grid.ny="$ny" --set flow.grid.nz="$nz" \
  --set flow.stats.start_time="$(/usr/bin/python3 -c "print($DEVELOP_TIME / 2)")" "$@"
[ "$dev_dir/checkpoint.h5" -ef "$state" ] || cp "$dev_dir/checkpoint.h5" "$state"
