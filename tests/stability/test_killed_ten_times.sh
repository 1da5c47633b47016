# A two-group LES (cases/hard/two_groups_stopped.toml, 1500 steps, 1 rank)
# killed with -9 ten times and continued each time from the checkpoint it left
# (every 5 steps and every 0.3 s of wall time): the run ends with the outputs of
# the uninterrupted one, and no file torn.
#
# Each kill is set by the run's own progress, read from its folder, never by a
# wall-clock guess, so the verdict is the same on a faster or a slower machine:
# odd attempts kill while a checkpoint is being written (its .tmp is there),
# even ones just after the n-th completed checkpoint (n = 1..3). Ten attempts
# advance the run by at most ~60 of its 300 checkpoints, so every one of them
# must find a running process to kill.
source "$(dirname "$0")/common.sh"
SAME="/usr/bin/python3 $SRC/tests/integration/same_results.py"
SCENE=$HARD/two_groups_stopped.toml
KILLED=(-q --set run.checkpoint_interval=5 --set run.checkpoint_wall_interval=0.005)

# The checkpoint's identity: an atomic rename gives it a new inode and mtime.
checkpoint_id() { stat -c '%i %y' "$1/checkpoint.h5" 2>/dev/null || echo none; }

# Waits until the run $1 writing into $2 has completed $3 checkpoints (mode
# "done") or is inside the write of one after $3 - 1 completed (mode "writing");
# returns 1 when the run ended first.
wait_for_progress() {
  local pid=$1 dir=$2 want=$3 mode=$4 seen=0 last now
  last=$(checkpoint_id "$dir")
  while kill -0 "$pid" 2>/dev/null; do
    if [ "$mode" = writing ] && [ "$seen" -ge $((want - 1)) ] && [ -e "$dir/checkpoint.h5.tmp" ]; then
      return 0
    fi
    now=$(checkpoint_id "$dir")
    if [ "$now" != "$last" ]; then
      seen=$((seen + 1))
      last=$now
    fi
    [ "$mode" = done ] && [ "$seen" -ge "$want" ] && return 0
    # Writes too short for the poll to catch: kill after two more completed ones.
    [ "$mode" = writing ] && [ "$seen" -ge $((want + 2)) ] && return 0
    sleep 0.005
  done
  return 1
}

"$SALTO" run "$SCENE" -o "$WORK/whole" "${KILLED[@]}"
kills=0 inside_writes=0
mkdir -p "$WORK/killed"
for attempt in $(seq 1 10); do
  from=()
  [ -f "$WORK/killed/checkpoint.h5" ] && from=(--set "run.restart=\"$WORK/killed/checkpoint.h5\"")
  "$SALTO" run "$SCENE" -o "$WORK/killed" "${KILLED[@]}" "${from[@]}" &
  pid=$!
  mode=done
  [ $((attempt % 2)) -eq 1 ] && mode=writing
  if wait_for_progress $pid "$WORK/killed" $((1 + attempt % 3)) $mode; then
    [ -e "$WORK/killed/checkpoint.h5.tmp" ] && inside_writes=$((inside_writes + 1))
    kill -9 $pid 2>/dev/null && kills=$((kills + 1))
  fi
  wait $pid 2>/dev/null || true
  # What a killed run leaves is whole or absent (written to .tmp, then renamed).
  for f in "$WORK"/killed/summary.json "$WORK"/killed/groups/*/summary.json; do
    [ -f "$f" ] || continue
    /usr/bin/python3 -c "import json, sys; json.load(open(sys.argv[1]))" "$f" ||
      fail "kill $attempt left a torn $f"
  done
  [ -f "$WORK/killed/checkpoint.h5" ] || fail "kill $attempt left no checkpoint to continue from"
done
[ "$kills" -eq 10 ] || fail "only $kills of 10 runs were still running at their kill"
"$SALTO" run "$SCENE" -o "$WORK/killed" "${KILLED[@]}" --set "run.restart=\"$WORK/killed/checkpoint.h5\""
$SAME "$WORK/whole" "$WORK/killed" || fail "a run killed $kills times differs from the whole run"
echo "killed $kills times with -9 ($inside_writes inside a checkpoint write) and continued:" \
  "the same outputs as the run uninterrupted"
