# Dense layer (cases/hard/dense_layer.toml, 10 % by volume, collisions): a
# warning that the scene is past the dilute range, no overlap left at the end
# of any step deeper than 1 % of d, no grain in the bed, no kinetic energy
# gained over any step's collisions; 1 and 2 ranks agree.
source "$(dirname "$0")/common.sh"
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$HARD/dense_layer.toml" -o "$WORK/d$np" -q \
    --set particles.end_time=100.0 2> "$WORK/err$np"
done
grep -q "past the dilute range" "$WORK/err1" || fail "no dilute-range warning: $(cat "$WORK/err1")"
$CHECK "$WORK/d1/summary.json" "${CLEAN[@]}" 'particles.audit.collision_checks == 5000' \
  'particles.audit.max_overlap < 0.01' 'particles.audit.max_collision_energy_gain <= 0' \
  'particles.collisions_per_particle > 100' 'particles.H_mean > 0.2' 'particles.H_mean < 2.0' \
  || fail "dense layer"
cmp "$WORK/d1/jumps.csv" "$WORK/d2/jumps.csv" || fail "jumps differ between 1 and 2 ranks"
echo "test_dense_layer: every check passed"
