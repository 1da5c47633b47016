# Two-way coupling at the thesis's highest concentration (cases/hard/
# two_way_dense.toml, 400 grains with collisions feeding back into the LES, 2
# ranks), at reduced length: the flow stays bounded and finite, the grains
# clean (finite, none in the bed, overlaps below 1 % of d, none faster than
# 30 u*, above any fluid speed here) and the bulk velocity within 8 % of the
# same scene without feedback. Over t = 3-8 h/u_tau on this 32 x 48 x 32 grid
# one realisation of U_bulk+ is known to about 2 %: four seeds gave 17.81-18.06
# one-way and 17.95-18.78 two-way (the feedback takes part of the wall stress:
# Re_tau from the wall shear 157-162 against 167), so two-way runs 0.1-5.4 %
# above one-way; 8 % is that spread with its noise.
source "$(dirname "$0")/common.sh"
for coupling in true false; do
  $MPIRUN -np 2 "$SALTO" run "$HARD/two_way_dense.toml" -o "$WORK/$coupling" -q \
    --set run.end_time=8.0 --set particles.release_time=3.0 --set flow.stats.start_time=3.0 \
    --set particles.two_way=$coupling
  $CHECK "$WORK/$coupling/summary.json" "${CLEAN[@]}" 'particles.audit.max_overlap < 0.01' \
    'particles.jumps > 100' 'flow.u_bulk_plus > 10' 'flow.u_bulk_plus < 25' \
    'particles.audit.max_speed < 30' || fail "two_way = $coupling"
done
/usr/bin/python3 - "$WORK/true/summary.json" "$WORK/false/summary.json" <<'PY' || fail "feedback"
import json, sys
two, one = (json.load(open(f))["flow"]["u_bulk_plus"] for f in sys.argv[1:3])
print(f"  U_bulk+ two-way {two:.3f}, one-way {one:.3f} ({100 * (two / one - 1):+.2f} %)")
assert abs(two / one - 1.0) < 0.08
PY
echo "test_two_way_dense: every check passed"
