# The LES at its step limit (cases/hard/les_cfl_limit.toml, adaptive steps at
# CFL 2 from the initial condition, 2 ranks): bounded, finite, the CFL held,
# and its mean flow that of the same case at CFL 1 (U_bulk+ and Re_tau over
# t = 3-5 h/u_tau within 3 %; they differ by 0.6 % and 0.55 %).
# Then a new run from its checkpoint (flow.init.type = "state") with a fixed
# step far too large: exit 3, a message that names the key to change and the
# last good state, that state intact, and a command that continues from it
# with half the step, which runs as written.
source "$(dirname "$0")/common.sh"
$MPIRUN -np 2 "$SALTO" run "$HARD/les_cfl_limit.toml" -o "$WORK/a" -q --set run.end_time=5.0 \
  --set flow.stats.start_time=3.0
$MPIRUN -np 2 "$SALTO" run "$HARD/les_cfl_limit.toml" -o "$WORK/cfl1" -q --set run.end_time=5.0 \
  --set flow.stats.start_time=3.0 --set flow.time.cfl=1.0
/usr/bin/python3 - "$WORK/a/summary.json" "$WORK/cfl1/summary.json" <<'PY' || fail "LES at CFL 2"
import json, sys
at2, at1 = (json.load(open(f))["flow"] for f in sys.argv[1:])
for key in ("u_bulk_plus", "re_tau"):
    change = at2[key] / at1[key] - 1
    print(f"  {key}: {at2[key]:.3f} at CFL 2, {at1[key]:.3f} at CFL 1 ({100 * change:+.2f} %)")
    assert abs(change) < 0.03, f"{key} at CFL 2 is {100 * change:+.2f} % from CFL 1"
PY
/usr/bin/python3 - "$WORK/a/history.csv" <<'PY' || fail "history"
import sys
import numpy as np
h = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
assert np.all(np.isfinite(h["u_bulk_plus"])) and np.all(np.isfinite(h["cfl"]))
print(f"  {len(h)} rows: CFL max {h['cfl'].max():.3f}, U_bulk+ {h['u_bulk_plus'].min():.2f}-{h['u_bulk_plus'].max():.2f}")
assert h["cfl"].max() < 2.0 * 1.05 and h["u_bulk_plus"].max() < 25
PY
cp "$WORK/a/checkpoint.h5" "$WORK/start.h5"
set +e
$MPIRUN -np 2 "$SALTO" run "$HARD/les_cfl_limit.toml" -o "$WORK/b" -q \
  --set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/start.h5\"" --set run.end_time=10.0 \
  --set flow.time.fixed_dt=0.02 \
  --set run.checkpoint_interval=5 2> "$WORK/b.err"
code=$?
set -e
cat "$WORK/b.err"
[ $code -eq 3 ] || fail "a fixed step far too large gave exit $code, not 3"
grep -q "flow.time.fixed_dt" "$WORK/b.err" || fail "the message does not name flow.time.fixed_dt"
cmp "$WORK/a/checkpoint.h5" "$WORK/start.h5" || fail "the starting checkpoint changed"
good=$(grep -o "the last good state, [^ ]*" "$WORK/b.err" | sed 's/.*state, //')
[ -f "$good" ] || fail "the named state $good is missing"
# The advice is a command that runs as written: it continues the run from the
# last good state with half the step (here bounded to 20 steps).
advice=$(grep -o "is intact; continue from it with half the step: salto run .*" "$WORK/b.err" |
  sed 's/^.*half the step: //')
[ -n "$advice" ] || fail "no command to continue from the last good state"
grep -qF -- "--set flow.time.fixed_dt=0.01" <<<"$advice" || fail "the command does not halve the step: $advice"
mkdir -p "$WORK/bin" && ln -sf "$(readlink -f "$SALTO")" "$WORK/bin/salto"
(export PATH="$WORK/bin:$PATH" && eval "$MPIRUN -np 2 $advice -q --set run.steps=20") ||
  fail "the advised command does not run: $advice"
$CHECK "$WORK/b/summary.json" 'flow.u_bulk_instant > 0' 'flow.steps > 20' || fail "continued run"
# The step's phases are timed (a loop run twice once zeroed them at the end).
$CHECK "$WORK/a/summary.json" 'timing.phases_s.momentum_terms > 0' \
  'timing.phases_s.pressure_solve > 0' 'timing.phases_s.implicit_diffusion > 0' ||
  fail "the step's phases are not timed"
echo "test_les_cfl_limit: every check passed"
