#!/usr/bin/env bash
# The grain kernels' figures, back to back with one build: the log law, the
# live LES on the quickstart grid (the same 3000 grains, all forces, no
# collisions), BM_FreeFlight/4 and BM_GrainsInLes on the thesis grid (6,500
# grains, with and without collisions, double and single-precision samples),
# and the machine's limits (BM_MachineTriad, BM_MachineRandomLines,
# BM_MachineFmaPeak). Repeats everything REPEAT times (2).
#   bash bench/run_grain_targets.sh            (repo root; SALTO, BENCH for other builds)
set -euo pipefail
SALTO=${SALTO:-build/salto}
BENCH=${BENCH:-build/bench/bench_kernels}
REPEAT=${REPEAT:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); 1 rank"
echo
echo "| run | what | ns/grain/step (or the limit) |"
echo "|---|---|---|"
for r in $(seq "$REPEAT"); do
  "$SALTO" run cases/saltation_concentration.toml -o "$out/loglaw" -q \
    --set particles.count=3000 --set particles.collisions=false
  /usr/bin/python3 tools/bench_tables.py grain_run "$out/loglaw/summary.json" "$r" \
    "log law, 3000 grains, all forces, no collisions"
  "$SALTO" run cases/quickstart.toml -o "$out/les" -q --set particles.count=3000 \
    --set particles.collisions=false --set particles.seed_height=4 --set run.end_time=12
  /usr/bin/python3 tools/bench_tables.py grain_run "$out/les/summary.json" "$r" \
    "live LES, quickstart grid 32 x 48 x 32, the same grains"
  "$BENCH" --benchmark_filter='FreeFlight/4|GrainsInLes/6500|Machine' \
    --benchmark_format=json > "$out/bench.json" 2> /dev/null
  /usr/bin/python3 tools/bench_tables.py gbench "$out/bench.json" "$r"
done
