# A blow-up exits 3 and keeps the last good checkpoint; a run killed at a
# random moment never leaves a broken checkpoint.
source "$(dirname "$0")/common.sh"
# A run killed inside MPI_File_open leaves Open MPI's per-file-name semaphore
# taken (/dev/shm/sem.OMPIO_checkpoint.h5.tmp); later runs must not wait on it.
"$HOLD_SEMAPHORE" take checkpoint.h5.tmp
trap 'rm -rf "$WORK"; "$HOLD_SEMAPHORE" release checkpoint.h5.tmp' EXIT
for np in 1 2; do
  set +e
  timeout 60 $MPIRUN -np $np "$SALTO" run "$CASE" -o "$WORK/held$np" "${SMALL[@]}" \
    --set run.steps=2 --set run.checkpoint_interval=1
  rc=$?
  set -e
  [ $rc -eq 0 ] || fail "checkpoint on $np rank(s) beside a taken file semaphore: exit $rc (124: hung)"
done
"$SALTO" run "$CASE" -o "$WORK/blow" "${SMALL[@]}" --set run.steps=10
good=$(md5sum < "$WORK/blow/checkpoint.h5")
# A new run from that state, in the same folder, with a time step far past the
# CFL limit: the state it starts from is its input, and stays as it was.
STATE=(--set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/blow/checkpoint.h5\"")
set +e
"$SALTO" run "$CASE" -o "$WORK/blow" "${SMALL[@]}" --set run.steps=200 \
  --set flow.time.fixed_dt=0.5 "${STATE[@]}" 2>"$WORK/blow.err"
rc=$?
set -e
[ $rc -eq 3 ] || fail "blow-up exited $rc, expected 3: $(cat "$WORK/blow.err")"
grep -q "numerical failure" "$WORK/blow.err" || fail "no numerical-failure message"
echo "ok: $(cat "$WORK/blow.err")"
[ "$(md5sum < "$WORK/blow/checkpoint.h5")" = "$good" ] || fail "the state the run started from was replaced"
# The kept checkpoint is a good state: a run from it with a sane dt runs.
"$SALTO" run "$CASE" -o "$WORK/resume" "${SMALL[@]}" --set run.steps=2 "${STATE[@]}" ||
  fail "cannot start from the kept checkpoint"
for attempt in 1 2 3; do
  "$SALTO" run "$CASE" -o "$WORK/kill$attempt" "${SMALL[@]}" --set run.steps=100000 \
    --set run.checkpoint_interval=1 &
  pid=$!
  sleep "$(awk -v a=$attempt 'BEGIN{srand(a); print 1.0 + rand()}')"
  kill -9 $pid
  wait $pid 2>/dev/null || true
  [ -f "$WORK/kill$attempt/checkpoint.h5" ] || fail "no checkpoint after kill $attempt"
  "$SALTO" run "$CASE" -o "$WORK/after$attempt" "${SMALL[@]}" --set run.steps=1 \
    --set "run.restart=\"$WORK/kill$attempt/checkpoint.h5\"" ||
    fail "checkpoint left by kill $attempt is broken"
done
# SIGTERM (1 and 2 ranks) and SIGINT (grains only) end a run with its outputs so far
# and, for the LES, a checkpoint to continue from.
for np in 1 2; do
  launch=("$SALTO") # mpirun reports a rank's exit code 143 as its own 1
  [ $np -eq 1 ] || launch=($MPIRUN -np $np "$SALTO")
  "${launch[@]}" run "$CASE" -o "$WORK/term$np" "${SMALL[@]}" --set run.steps=1000000 &
  pid=$!
  sleep 3
  kill -TERM $pid
  set +e; wait $pid; rc=$?; set -e
  [ $rc -eq 143 ] || [ $np -eq 2 -a $rc -ne 0 ] || fail "SIGTERM on $np rank(s): exit $rc"
  grep -q '"status": "stopped by SIGTERM"' "$WORK/term$np/summary.json" ||
    fail "no summary after SIGTERM on $np rank(s)"
  [ -s "$WORK/term$np/profiles.csv" ] || fail "no profiles after SIGTERM on $np rank(s)"
  "$SALTO" run "$CASE" -o "$WORK/term$np" "${SMALL[@]}" --set run.steps=2 \
    --set "run.restart=\"$WORK/term$np/checkpoint.h5\"" || fail "no restart after SIGTERM"
done
"$SALTO" run "$SRC/cases/saltation_validation.toml" -o "$WORK/int" -q \
  --set particles.end_time=1e7 --set particles.count=20 2> "$WORK/int.err" &
pid=$!
sleep 3
kill -INT $pid
set +e; wait $pid; rc=$?; set -e
[ $rc -eq 130 ] || fail "SIGINT of a grain run: exit $rc, expected 130"
grep -q '"status": "stopped by SIGINT"' "$WORK/int/summary.json" || fail "no summary after SIGINT"
[ -s "$WORK/int/jumps.csv" ] || fail "no jumps.csv after SIGINT"
# ... and a checkpoint of the grains it continues from, with the command
# that does so, which runs as written (here for 5 more steps).
advice=$(grep -o "continue with: salto run .*" "$WORK/int.err" | sed 's/^continue with: //')
grep -qF -- "--set 'run.restart=\"$WORK/int/checkpoint.h5\"'" <<<"$advice" ||
  fail "no command to continue after SIGINT: $(cat "$WORK/int.err")"
mkdir -p "$WORK/bin" && ln -sf "$(readlink -f "$SALTO")" "$WORK/bin/salto"
(export PATH="$WORK/bin:$PATH" && eval "$advice -q --set run.steps=5") ||
  fail "the advised command does not continue after SIGINT: $advice"
# Progress into a pipe that closes (`| head -1`): the run goes on to the end and its
# summary replaces the earlier one whole. PETSc's signal handler once made this exit 59.
"$SALTO" run "$CASE" -o "$WORK/pipe" "${SMALL[@]}" --set run.steps=2
LOUD=()
for arg in "${SMALL[@]}"; do [ "$arg" = -q ] || LOUD+=("$arg"); done
set +e
"$SALTO" run "$CASE" -o "$WORK/pipe" "${LOUD[@]}" --set run.steps=40 \
  --set run.progress_interval_s=0 2>&1 | head -1 > /dev/null
rc=${PIPESTATUS[0]}
set -e
[ "$rc" -eq 0 ] || fail "a closed progress pipe ended the run with exit $rc"
grep -q '"steps": 40' "$WORK/pipe/summary.json" || fail "summary.json after a closed pipe is not the new run's"
ls "$WORK/pipe" | grep -q '\.tmp$' && fail "a temporary file was left behind"
echo "test_crash_safety: every check passed"
