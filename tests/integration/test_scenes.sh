# Every scene in cases/ passes `salto check`; the default scene of `make run`
# (cases/quickstart.toml) runs end to end, shortened, with its grains, and a
# thesis scene runs in replay of the snapshots the quickstart stored.
source "$(dirname "$0")/common.sh"
# Replay scenes need their stored LES: without it `check` says so (exit 2); with
# the quickstart's snapshots (and its grid) they pass, below.
replays=()
for c in "$SRC"/cases/*.toml; do
  if grep -q '^mode = "replay"' "$c"; then
    replays+=("$c")
    set +e; msg=$("$SALTO" check "$c" 2>&1); rc=$?; set -e
    [ $rc -eq 2 ] && grep -q "flow.replay.file" <<<"$msg" ||
      fail "check of $(basename "$c") without its snapshots: exit $rc ($msg)"
  else
    "$SALTO" check "$c" > /dev/null || fail "salto check $(basename "$c")"
  fi
done
[ ${#replays[@]} -gt 0 ] || fail "no replay scene found: the check above tested nothing"
"$SALTO" run "$SRC/cases/quickstart.toml" -o "$WORK/qs" --set run.end_time=1.5 \
  --set particles.release_time=0.5 --set run.snapshot_interval=10 2> "$WORK/qs.log" ||
  fail "quickstart: $(tail -5 "$WORK/qs.log")"
for f in summary.json profiles.csv fields.xdmf checkpoint.h5 jumps.csv dispersion.csv \
         particles.xdmf trajectories.csv snapshots.h5; do
  [ -s "$WORK/qs/$f" ] || fail "quickstart did not write $f"
done
grep -q "salto: grains:" "$WORK/qs.log" || fail "no grain summary in the quickstart's closing lines"
jumps=$(($(wc -l < "$WORK/qs/jumps.csv") - 1))
[ "$jumps" -gt 100 ] || fail "only $jumps jumps in the quickstart"
QS_GRID=(--set flow.re_tau=180.0 --set flow.grid.nx=32 --set flow.grid.ny=48 --set flow.grid.nz=32
         --set "flow.replay.file=\"$WORK/qs/snapshots.h5\"" --set flow.roughness.height=0.0)
# The thesis scenes replay a rough-walled LES: against the smooth quickstart's
# snapshots, their own crest height is refused (the grains' bed is the LES's).
set +e; msg=$("$SALTO" check "$SRC/cases/thesis_validation.toml" "${QS_GRID[@]:0:10}" 2>&1); rc=$?; set -e
[ $rc -eq 2 ] && grep -q "flow.roughness.height = 0, the case has 0.033" <<<"$msg" ||
  fail "a replay onto another roughness height: exit $rc ($msg)"
# (On the Re_tau = 180 stand-in the bed is 3.3 times shorter in d: the 6500-grain
# groups need a deeper seeding layer to start apart.)
for c in "${replays[@]}"; do
  "$SALTO" check "$c" "${QS_GRID[@]}" --set particles.seed_height=10.0 > /dev/null ||
    fail "check of $(basename "$c") with snapshots"
done
"$SALTO" run "$SRC/cases/thesis_validation.toml" -o "$WORK/tv" -q \
  --set flow.re_tau=180.0 --set flow.grid.nx=32 --set flow.grid.ny=48 --set flow.grid.nz=32 \
  --set "flow.replay.file=\"$WORK/qs/snapshots.h5\"" --set particles.end_time=200.0 \
  --set flow.roughness.height=0.0 ||
  fail "thesis_validation in replay of the quickstart snapshots"
grep -q '"jumps"' "$WORK/tv/summary.json" || fail "no jump statistics in the replay"
# particles.xdmf draws the grains inside the box that fields.xdmf draws (2 pi x 2 x pi h).
/usr/bin/python3 - "$WORK/tv/particles.h5" <<'PY' || fail "grains drawn outside the periodic box"
import sys, math, h5py
with h5py.File(sys.argv[1], "r") as f:
    xyz, far = f["xyz"][...], f["xyz_unwrapped"][...]
assert far[:, 0].max() > 2 * math.pi, "no grain crossed the box: the test would not see a difference"
assert xyz[:, 0].min() >= 0 and xyz[:, 0].max() < 2 * math.pi, (xyz[:, 0].min(), xyz[:, 0].max())
assert xyz[:, 2].min() >= 0 and xyz[:, 2].max() < math.pi, (xyz[:, 2].min(), xyz[:, 2].max())
assert 0 <= xyz[:, 1].min() and xyz[:, 1].max() <= 2
print(f"grains in the box; travelled up to x = {far[:, 0].max():.1f} h")
PY
echo "quickstart: $jumps jumps; replayed thesis scene ran"
# A run too short for any jump reports no jump statistics (null), not H = 0.
"$SALTO" run "$SRC/cases/saltation_validation.toml" -o "$WORK/nojump" --set particles.end_time=0.2 \
  --set particles.count=3 2> "$WORK/nojump.log"
grep -q '"jumps": 0' "$WORK/nojump/summary.json" || fail "the short run has jumps: the test would see nothing"
grep -q '"H_mean": null' "$WORK/nojump/summary.json" || fail "zero jumps reported with a number for H_mean"
grep -q "no jumps kept" "$WORK/nojump.log" || fail "zero jumps not said in the closing lines"
echo "test_scenes: every check passed"
