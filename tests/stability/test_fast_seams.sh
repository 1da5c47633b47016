# Grains faster than the bed is long (cases/hard/fast_seams.toml: 15 d per
# step over a 6 d x 8 d bed, elastic collisions, weight only): every grain
# kept, finite, none in the bed or overlapping, the total energy conserved (to
# round-off without grain collisions, 1e-3 with them); 1 and 2 ranks (slabs 4 d
# wide) give the same jumps, at three launch speeds.
source "$(dirname "$0")/common.sh"
for np in 1 2; do
  $MPIRUN -np $np "$SALTO" run "$HARD/fast_seams.toml" -o "$WORK/s$np" -q \
    --set particles.end_time=500.0
done
$CHECK "$WORK/s1/summary.json" "${CLEAN[@]}" 'particles.count == 12' \
  'particles.audit.max_overlap < 0.01' 'particles.audit.max_speed > 100' \
  'particles.audit.max_collision_energy_gain <= 1e-12' \
  'particles.particle_collisions > 20' || fail "fast grains"
cmp "$WORK/s1/jumps.csv" "$WORK/s2/jumps.csv" || fail "jumps differ between 1 and 2 ranks"
# Other launches: grains that fly out of their owner's slab within a step are
# met there by the other rank's grains when overlaps are pushed apart (before
# the fix the ranks differed at launch_v 38, 39, 41 and 42).
for v in 39.0 42.0; do
  for np in 1 2; do
    $MPIRUN -np $np "$SALTO" run "$HARD/fast_seams.toml" -o "$WORK/v$v-$np" -q \
      --set particles.end_time=500.0 --set particles.launch_v=$v
  done
  cmp "$WORK/v$v-1/jumps.csv" "$WORK/v$v-2/jumps.csv" ||
    fail "jumps differ between 1 and 2 ranks at launch_v = $v"
done
cmp "$WORK/s1/particles.h5" "$WORK/s2/particles.h5" >/dev/null || \
  /usr/bin/python3 - "$WORK/s1/particles.h5" "$WORK/s2/particles.h5" <<'PY' || fail "final states differ"
import sys
import h5py
import numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
assert len(a["id"]) == len(b["id"]) == 12
ia, ib = np.argsort(a["id"][:]), np.argsort(b["id"][:])
assert np.array_equal(a["xyz_unwrapped"][:][ia], b["xyz_unwrapped"][:][ib])
PY
# Energy, per unit grain mass: kinetic + (submerged weight / s) x height. Without
# grain collisions the flights and bed rebounds keep it to round-off (the impact
# found on the exact parabola; measured 2e-9, 2e-5 when found on the chord).
# With them, the collision step moves a grain at constant velocity after its
# collision and lifts one driven into the bed to the contact level: first order
# in dt, and a few such events decide the drift (measured over launch_v 36-46:
# 2e-9 to 6.5e-4, the older chord crossing alike, 2e-5 to 6.4e-4).
"$SALTO" run "$HARD/fast_seams.toml" -o "$WORK/free" -q --set particles.end_time=500.0 \
  --set particles.collisions=false
energy_drift() { # run folder, largest allowed relative drift
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
import numpy as np
run, limit = sys.argv[1], float(sys.argv[2])
s = 1.0 + json.load(open(f"{run}/summary.json"))["case"]["particles"]["r"]  # rho_s / rho
a = np.genfromtxt(f"{run}/trajectories.csv", delimiter=",", names=True)
energy = []
for t in np.unique(a["time"]):
    b = a[a["time"] == t]
    assert len(b) == 12
    energy.append(np.sum(0.5 * (b["u"]**2 + b["v"]**2 + b["w"]**2) - b["F_weight_y"] / s * (b["y"] - 0.5)))
drift = np.max(np.abs(np.array(energy) / energy[0] - 1.0))
print(f"  {run.split('/')[-1]}: total energy over {len(energy)} samples: largest relative drift {drift:.2e}")
assert drift < limit
PY
}
energy_drift "$WORK/free" 1e-7 || fail "energy not conserved without collisions"
energy_drift "$WORK/s1" 1e-3 || fail "energy not conserved with collisions"
echo "test_fast_seams: every check passed"
