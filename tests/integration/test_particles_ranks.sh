# A saltation run with grain collisions, migration and ghost copies gives the
# same jumps and dispersion on 1 and 2 ranks; a particle-only scene builds no LES.
source "$(dirname "$0")/common.sh"
PCASE=$SRC/cases/saltation_concentration.toml
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$PCASE" -o "$WORK/p$np" -q --set particles.count=300 \
    --set particles.end_time=60 --set particles.lx=60.0 --set particles.lz=30.0
done
cmp "$WORK/p1/jumps.csv" "$WORK/p2/jumps.csv" || fail "jumps differ between 1 and 2 ranks"
cmp "$WORK/p1/dispersion.csv" "$WORK/p2/dispersion.csv" || fail "dispersion differs between 1 and 2 ranks"
collisions=$(grep -o '"particle_collisions": [0-9]*' "$WORK/p1/summary.json" | grep -o '[0-9]*$')
[ "$collisions" -gt 50 ] || fail "only $collisions grain collisions: the test would not see a difference"
grep -q '"particle_collisions": '"$collisions" "$WORK/p2/summary.json" || fail "collision counts differ"
# No flow phases in a particle-only run.
grep -q 'momentum_terms' "$WORK/p1/summary.json" && fail "a log-law scene ran the LES"
echo "jumps: $(wc -l < "$WORK/p1/jumps.csv") lines identical; $collisions grain collisions on both"
echo "test_particles_ranks: every check passed"
