# A two-group LES (cases/hard/two_groups_stopped.toml, 1500 steps, 1 rank)
# killed with -9 at random moments and continued each time from the checkpoint
# it left (every 5 steps and every 0.3 s of wall time), ten times, the run ends
# with the outputs of the uninterrupted one, and no file torn.
source "$(dirname "$0")/common.sh"
SAME="/usr/bin/python3 $SRC/tests/integration/same_results.py"
SCENE=$HARD/two_groups_stopped.toml
KILLED=(-q --set run.checkpoint_interval=5 --set run.checkpoint_wall_interval=0.005)
"$SALTO" run "$SCENE" -o "$WORK/whole" "${KILLED[@]}"
kills=0
for attempt in $(seq 1 10); do
  from=()
  [ -f "$WORK/killed/checkpoint.h5" ] && from=(--set "run.restart=\"$WORK/killed/checkpoint.h5\"")
  "$SALTO" run "$SCENE" -o "$WORK/killed" "${KILLED[@]}" "${from[@]}" &
  pid=$!
  sleep "$(awk -v a="$attempt" 'BEGIN{srand(a); print 0.4 + 0.8 * rand()}')"
  kill -9 $pid 2>/dev/null && kills=$((kills + 1))
  wait $pid 2>/dev/null || true
  # What a killed run leaves is whole or absent (written to .tmp, then renamed).
  for f in "$WORK"/killed/summary.json "$WORK"/killed/groups/*/summary.json; do
    [ -f "$f" ] || continue
    /usr/bin/python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$f" ||
      fail "kill $attempt left a torn $f"
  done
done
[ "$kills" -ge 5 ] || fail "only $kills of 10 runs were killed before they ended: the test is too short"
"$SALTO" run "$SCENE" -o "$WORK/killed" "${KILLED[@]}" --set "run.restart=\"$WORK/killed/checkpoint.h5\""
$SAME "$WORK/whole" "$WORK/killed" || fail "a run killed $kills times differs from the whole run"
echo "killed $kills times with -9 and continued: the same outputs as the run uninterrupted"
echo "1 passed, 0 failed"
