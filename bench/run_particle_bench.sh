#!/usr/bin/env bash
# Particle model cost: ns per particle per step by force set (1000 grains, no
# grain collisions), and the cost with grain collisions at 1000, 3000, 6500 and
# 50,000 grains, both on the thesis bed footprint (concentration rising) and
# on a footprint grown with the count (fixed concentration: must stay flat if
# the collision search is O(N)). Usage: bench/run_particle_bench.sh  (repo root)
set -euo pipefail
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
CASE=cases/saltation_concentration.toml
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); 1 rank"
report() { # label, folder
  /usr/bin/python3 tools/bench_tables.py particles "$2/summary.json" "$1"
}
echo
echo "| forces | grains | ns/particle/step | collisions/grain | phases (ns/particle/step) |"
echo "|---|---|---|---|---|"
all='"weight","drag","lift","basset","magnus","added_mass","fluid_acceleration"'
for set in 'drag:["weight","drag"]' 'all but Basset:["weight","drag","lift","magnus","added_mass","fluid_acceleration"]' \
           "all:[$all]" 'all but lift:["weight","drag","basset","magnus","added_mass","fluid_acceleration"]' \
           'all but Magnus:["weight","drag","lift","basset","added_mass","fluid_acceleration"]'; do
  label=${set%%:*}
  forces=${set#*:}
  build/salto run $CASE -o "$out/f" -q --set particles.count=1000 --set particles.collisions=false \
    --set particles.end_time=200 --set "particles.forces=$forces"
  report "$label" "$out/f"
done
echo
echo "| grain collisions, footprint | grains | ns/particle/step | collisions/grain | phases (ns/particle/step) |"
echo "|---|---|---|---|---|"
for n in 1000 3000 6500 50000; do
  steps=$(( n > 10000 ? 1000 : 5000 ))
  build/salto run $CASE -o "$out/c" -q --set particles.count=$n --set run.steps=$steps
  report "thesis 255 d x 127.5 d" "$out/c"
  scale=$(awk -v n=$n 'BEGIN{print sqrt(n/1000.0)}')
  build/salto run $CASE -o "$out/s" -q --set particles.count=$n --set run.steps=$steps \
    --set particles.lx=$(awk -v s=$scale 'BEGIN{print 255*s}') \
    --set particles.lz=$(awk -v s=$scale 'BEGIN{print 127.5*s}')
  report "grown with N (0.031 grains/d^2)" "$out/s"
done
