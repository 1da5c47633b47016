# Grazing launches that end at rest (cases/hard/resting_grazing.toml): at the
# end every grain rests exactly on the contact level (none sank, none crept
# through the bed) and a run twice as long leaves each one where it was.
source "$(dirname "$0")/common.sh"
for t in 2000.0 4000.0; do
  "$SALTO" run "$HARD/resting_grazing.toml" -o "$WORK/r$t" -q --set particles.end_time=$t
  $CHECK "$WORK/r$t/summary.json" "${CLEAN[@]}" 'particles.rest_events >= 100' \
    'particles.bed_impacts > 1000' || fail "resting grains, end time $t"
done
/usr/bin/python3 - "$WORK/r2000.0/particles.h5" "$WORK/r4000.0/particles.h5" <<'PY' || fail "drift"
import sys
import h5py
import numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
y = b["xyz"][:, 1]
speed = np.linalg.norm(b["velocity"][:], axis=1)
drift = np.abs(a["xyz_unwrapped"][:] - b["xyz_unwrapped"][:]).max()
print(f"  {len(y)} grains: y in [{y.min()}, {y.max()}] d, largest speed {speed.max()}, "
      f"drift between the two ends {drift} d")
assert np.all(y == 0.5) and np.all(speed == 0.0) and drift == 0.0
PY
echo "test_resting_grazing: every check passed"
