#!/bin/bash
# Strong scaling of the coupled run: the smooth Re_tau = 590 channel on the
# thesis grid (cases/channel590.toml) from a developed state carried onto it,
# with GRAINS grains (collisions on) in the live flow, STEPS steps on 1 and on
# 2 ranks (or RANK_COUNTS); prints wall per step, flow ns/cell/step and grain
# ns/grain/step with the parallel efficiency, and the communication volumes
# per rank and step that the weak-scaling projection in docs/performance.md uses.
#   bash bench/run_scaling.sh   (environment: SALTO, FLOW_STATE, STEPS, GRAINS, RANK_COUNTS)
set -euo pipefail
SALTO=${SALTO:-build/salto}
FLOW_STATE=${FLOW_STATE:-output/channel590_develop/checkpoint.h5}
STEPS=${STEPS:-40}
GRAINS=${GRAINS:-6500}
RANK_COUNTS=${RANK_COUNTS:-"1 2"}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ -f "$FLOW_STATE" ] || bash studies/develop_state.sh cases/channel590.toml "$FLOW_STATE"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for n in $RANK_COUNTS; do
  mpirun --oversubscribe -np "$n" "$SALTO" run cases/channel590.toml -o "$out/np$n" -q \
    --set 'flow.init.type="state"' --set "flow.init.file=\"$FLOW_STATE\"" \
    --set run.steps="$STEPS" --set run.write_fields=false --set run.checkpoint_interval=0 \
    --set particles.count="$GRAINS" --set particles.collisions=true --set particles.tau_ratio=2.43 \
    --set particles.rp=73.0 --set particles.seed_height=3.0
done
/usr/bin/python3 tools/bench_tables.py scaling "$out" $RANK_COUNTS
