#!/usr/bin/env bash
# The portable build (-march=x86-64-v3, the default) against one for this CPU
# (SALTO_NATIVE=ON, -march=native) on the thesis grid, back to back: the flow
# step (cases/channel590.toml from its initial field, 1 and 2 ranks) and the
# grains in the live LES (BM_GrainsInLes, 6,500 grains with and without
# collisions), each measurement REPEATS times, the builds alternating.
#   bench/run_arch_bench.sh [STEPS] [REPEATS]   (from the repository root)
# Builds build/ and build-native/ as needed.
set -euo pipefail
steps=${1:-15}
repeats=${2:-2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# An existing build/ is built as it is configured (its warning flags kept).
if [ -f build/CMakeCache.txt ]; then cmake --build build -j 2 > /dev/null; else make -s build > /dev/null; fi
make -s build BUILD_DIR=build-native SALTO_NATIVE=ON > /dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)," \
  "AVX-512: $(grep -q avx512f /proc/cpuinfo && echo yes || echo no)"
echo
echo "| build | measurement | run | figure |"
echo "|---|---|---|---|"
for r in $(seq 1 "$repeats"); do
  for dir in build build-native; do
    name=$([ $dir = build ] && echo "x86-64-v3" || echo "native")
    for np in 1 2; do
      mpirun --oversubscribe --allow-run-as-root -np $np $dir/salto run cases/channel590.toml \
        -o "$out/$dir$np" -q --set run.steps="$steps" --set run.write_fields=false \
        --set run.checkpoint_interval=0
      ns=$(/usr/bin/python3 -c "import json, sys; print(round(json.load(open(sys.argv[1]))['timing']['flow_ns_per_cell_step'], 1))" \
        "$out/$dir$np/summary.json")
      echo "| $name | flow, thesis grid, $np rank(s), $steps steps | $r | $ns ns/cell/step |"
    done
    $dir/bench/bench_kernels --benchmark_filter='GrainsInLes/6500' --benchmark_format=json \
      2> /dev/null > "$out/bench.json"
    /usr/bin/python3 - "$out/bench.json" "$name" "$r" <<'PY'
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    ns = b["ns_per_grain_step"] * 1e9  # an inverted rate: seconds per grain step
    print(f"| {sys.argv[2]} | {b['name']} | {sys.argv[3]} | {ns:.0f} ns/grain/step |")
PY
  done
done
