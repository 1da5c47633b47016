# A refused run touches nothing: every input (a restart's flow, grains and
# records, the appended files it continues) is read and checked before the
# first write, so each refusal leaves the output folder byte for byte as it
# was (checksums). One run per folder: a second run into a folder in use is
# refused naming the holder; a killed run frees it, and its leftovers go.
# Scenes that cannot be what was meant: refused naming both numbers, or a
# warning with them. A full disk, a file-size limit or a folder removed mid-run
# names the file, exits 4 and keeps the last checkpoint. A blow-up's advice
# is a command that runs.
source "$(dirname "$0")/common.sh"
cat > "$WORK/scene.toml" <<'EOF'
[case]
name = "refusals"
[flow]
re_tau = 180.0
[flow.grid]
nx = 16
ny = 16
nz = 8
[flow.time]
fixed_dt = 0.002
[run]
end_time = 0.06
checkpoint_interval = 10
snapshot_interval = 10
write_fields = false
[particles]
count = 20
collisions = true
trace_count = 3
EOF
S=$WORK/scene.toml
RUN=$WORK/run
"$SALTO" run "$S" -o "$RUN" -q
sums() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }
# refused NAME TEXT FOLDER ARGS...: exit 2, the message names TEXT, FOLDER as it was.
refused() {
  local what=$1 text=$2 folder=$3
  shift 3
  local before
  before=$(sums "$folder")
  set +e
  msg=$("$SALTO" run "$S" -o "$folder" -q "$@" 2>&1)
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2 ($msg)"
  grep -qF -- "$text" <<<"$msg" || fail "$what: '$msg' does not name '$text'"
  [ "$(sums "$folder")" = "$before" ] || fail "$what: the output folder changed"
  echo "ok: $what -> $msg"
}
CONT=(--set run.end_time=0.1)

# 1. Every check before the first write: a restart's grains, its appended files.
grain_at() { # FILE INDEX HEIGHT: a copy of the run's checkpoint with one grain moved
  cp "$RUN/checkpoint.h5" "$1"
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r+") as f:
    y = f["grains/0/system/grains/y"]
    a = y[...]
    a[int(sys.argv[2])] = float(sys.argv[3])
    y[...] = a
PY
}
grain_at "$WORK/below.h5" 3 -100
refused "a restart's grain below the bed" "1 grain(s) outside the flow (one at -100 d" "$RUN" \
  "${CONT[@]}" --set "run.restart=\"$WORK/below.h5\""
grain_at "$WORK/above.h5" 5 1e9
refused "a restart's grain far above the channel" "outside the flow (one at 1e+09 d" "$RUN" \
  "${CONT[@]}" --set "run.restart=\"$WORK/above.h5\""
for gone in snapshots.h5 trajectories.csv; do
  rm -rf "$WORK/copy" && cp -a "$RUN" "$WORK/copy" && rm "$WORK/copy/$gone"
  refused "a restart whose $gone is missing" "$WORK/copy/$gone: a continued run appends" \
    "$WORK/copy" "${CONT[@]}" --set "run.restart=\"$WORK/copy/checkpoint.h5\""
done
# snapshots.h5 is appended in place: a write that failed (a full disk) can
# leave it unreadable; the refusal says how to go on, which runs.
rm -rf "$WORK/copy" && cp -a "$RUN" "$WORK/copy"
head -c 4096 "$RUN/snapshots.h5" > "$WORK/copy/snapshots.h5"
refused "a restart whose snapshots.h5 is cut short" "continue without them with --set run.snapshot_interval=0" \
  "$WORK/copy" "${CONT[@]}" --set "run.restart=\"$WORK/copy/checkpoint.h5\""
"$SALTO" run "$S" -o "$WORK/copy" -q "${CONT[@]}" --set "run.restart=\"$WORK/copy/checkpoint.h5\"" \
  --set run.snapshot_interval=0 || fail "the advice for an unreadable snapshots.h5 does not run"
# A new run from a state, and a replay, whose input is cut short.
head -c 4096 "$RUN/checkpoint.h5" > "$WORK/cut_state.h5"
refused "a state cut short" "$WORK/cut_state.h5: cannot open as an HDF5 file" "$RUN" \
  --set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/cut_state.h5\""
head -c 4096 "$RUN/snapshots.h5" > "$WORK/cut_snapshots.h5"
refused "a replay of snapshots cut short" "$WORK/cut_snapshots.h5" "$RUN" \
  --set 'flow.mode="replay"' --set "flow.replay.file=\"$WORK/cut_snapshots.h5\""
refused "a restart that changes the SGS model" "flow.sgs.model" "$RUN" "${CONT[@]}" \
  --set 'flow.sgs.model="none"' --set "run.restart=\"$RUN/checkpoint.h5\""
# Out of memory at set-up (ulimit -v): an LES's fields, then the grains of a
# log-law run.
for big in "--set flow.grid.nx=256 --set flow.grid.ny=256 --set flow.grid.nz=256" \
  "--set flow.mode=loglaw --set particles.count=3000000 --set particles.lx=4000 --set particles.lz=4000"; do
  before=$(sums "$RUN")
  read -r -a args <<<"$big"
  set +e
  msg=$( (ulimit -v 1500000 && "$SALTO" run "$S" -o "$RUN" -q "${args[@]}") 2>&1)
  rc=$?
  set -e
  [ $rc -eq 1 ] || fail "out of memory ($big): exit $rc, expected 1 ($msg)"
  grep -qF "out of memory" <<<"$msg" || fail "out of memory ($big): '$msg'"
  [ "$(sums "$RUN")" = "$before" ] || fail "out of memory ($big): the output folder changed"
  echo "ok: out of memory ($big) -> $msg"
done

# 2. One run per folder, on 1 and 2 ranks; a killed run frees its folder.
"$SALTO" run "$S" -o "$WORK/busy" -q --set run.end_time=100 &
holder=$!
for _ in $(seq 100); do [ -s "$WORK/busy/.salto.lock" ] && break; sleep 0.1; done
for np in 1 2; do
  set +e
  msg=$($MPIRUN -np $np "$SALTO" run "$S" -o "$WORK/busy" -q 2>&1)
  rc=$?
  set -e
  [ $rc -ne 0 ] || fail "a second run into a folder in use ran ($np rank(s))"
  grep -qF "output folder '$WORK/busy' is in use by another salto run (pid $holder on" <<<"$msg" ||
    fail "the refusal does not name the holder: $msg"
  echo "ok: a second run on $np rank(s) into a folder in use -> $(head -1 <<<"$msg")"
done
kill -9 $holder
wait $holder 2>/dev/null || true
echo "killed" > "$WORK/busy/checkpoint.h5.tmp"
echo "killed" > "$WORK/busy/checkpoint.h5.tmp-4242.lock"
msg=$("$SALTO" run "$S" -o "$WORK/busy" -q 2>&1) || fail "the folder of a killed run stays locked: $msg"
grep -qF "removed what an interrupted run left in $WORK/busy: checkpoint.h5.tmp" <<<"$msg" ||
  fail "the leftovers were not named: $msg"
ls -a "$WORK/busy" | grep -q '\.tmp' && fail "leftovers stay: $(ls -a "$WORK/busy")"
echo "ok: a killed run's folder is free again, its leftovers removed: $msg"

# 3. Scenes checked as physics.
refused "seed heights above the channel" "particles.seed_height' = 500 d puts grains above the channel's top" \
  "$RUN" --set particles.seed_height=500
refused "a seed floor above the seed height" "particles.seed_floor' = 3 d is above particles.seed_height = 2 d" \
  "$RUN" --set particles.seed_height=2 --set particles.seed_floor=3
warned() { # TEXT ARGS...: the run runs and warns with TEXT
  local text=$1
  shift
  msg=$("$SALTO" check "$S" "$@" 2>&1) || fail "check refused a scene that runs: $msg"
  grep -qF -- "$text" <<<"$msg" || fail "no warning '$text': $msg"
  echo "ok: warned: $(grep -F -- "$text" <<<"$msg")"
}
warned "particles.release_time = 1 h/u_tau is not before run.end_time = 0.06 h/u_tau" \
  --set particles.release_time=1
warned "particles.tau_ratio = 0.8: the bed stress is below the threshold of motion" \
  --set particles.tau_ratio=0.8
warned "particles.dt = 5 d/u* is longer than the grains' response time to the fluid" \
  --set particles.dt=5
cat > "$WORK/groups.toml" <<'EOF'
[case]
name = "groups"
[flow.grid]
nx = 16
ny = 16
nz = 8
[particles]
tau_ratio = 2.0
[[particles.group]]
name = "a"
count = 5
tau_ratio = 1.5
[[particles.group]]
name = "b"
count = 5
tau_ratio = 3.0
EOF
msg=$("$SALTO" check "$WORK/groups.toml" 2>&1)
grep -qF "key 'particles.tau_ratio' is set by every [[particles.group]] too" <<<"$msg" ||
  fail "no warning for a top-level key every group overrides: $msg"
refused "a misspelt key" "unknown key 'particles.seed_hieght'; did you mean 'particles.seed_height'?" \
  "$RUN" --set particles.seed_hieght=2

# 4. The file system fails: exit 4, the file named, the last checkpoint intact, no .tmp.
G=(--set flow.grid.nx=160 --set flow.grid.ny=32 --set flow.grid.nz=32 --set run.snapshot_interval=0
   --set run.checkpoint_interval=5)
"$SALTO" run "$S" -o "$WORK/big" -q --set run.end_time=0.01 "${G[@]}"
good=$(sha256sum < "$WORK/big/checkpoint.h5")
set +e
msg=$( (ulimit -f 5000 && "$SALTO" run "$S" -o "$WORK/big" -q "${G[@]}" \
  --set "run.restart=\"$WORK/big/checkpoint.h5\"") 2>&1)
rc=$?
set -e
[ $rc -eq 4 ] || fail "a file-size limit: exit $rc, expected 4 ($msg)"
grep -qF "salto: output failed: $WORK/big/checkpoint.h5.tmp: cannot write dataset" <<<"$msg" ||
  fail "a file-size limit: the file is not named: $msg"
grep -qF "file-size limit (ulimit -f)" <<<"$msg" || fail "a file-size limit is not said: $msg"
[ "$(sha256sum < "$WORK/big/checkpoint.h5")" = "$good" ] || fail "the last checkpoint changed"
ls "$WORK/big" | grep -q '\.tmp' && fail "a .tmp stays after the file-size limit"
echo "ok: a file-size limit -> $(grep 'output failed' <<<"$msg")"
"$SALTO" run "$S" -o "$WORK/big" -q --set run.end_time=0.02 "${G[@]}" \
  --set "run.restart=\"$WORK/big/checkpoint.h5\"" || fail "the kept checkpoint does not continue"
mkdir "$WORK/small"
if mount -t tmpfs -o size=6m tmpfs "$WORK/small" 2>/dev/null; then
  trap 'umount "$WORK/small" 2>/dev/null || true; rm -rf "$WORK"' EXIT
  set +e
  msg=$("$SALTO" run "$S" -o "$WORK/small/run" -q "${G[@]}" --set flow.grid.nx=96 \
    --set run.end_time=0.2 2>&1)
  rc=$?
  set -e
  [ $rc -eq 4 ] || fail "a full disk: exit $rc, expected 4 ($msg)"
  grep -qF "no space left on the device" <<<"$msg" || fail "a full disk is not said: $msg"
  ls "$WORK/small/run" | grep -q '\.tmp' && fail "a .tmp stays on the full disk"
  "$COMPARE" "$WORK/small/run/checkpoint.h5" "$WORK/small/run/checkpoint.h5" 0 ||
    fail "the last checkpoint on the full disk is not readable"
  echo "ok: a full disk -> $(grep 'output failed' <<<"$msg")"
  umount "$WORK/small"
  trap 'rm -rf "$WORK"' EXIT
else
  echo "skipped: a full disk (no tmpfs can be mounted here)"
fi
"$SALTO" run "$S" -o "$WORK/gone" -q "${G[@]}" --set flow.grid.nx=16 --set run.end_time=100 \
  --set run.checkpoint_interval=200 2> "$WORK/gone.err" &
pid=$!
for _ in $(seq 100); do [ -f "$WORK/gone/checkpoint.h5" ] && break; sleep 0.1; done
rm -rf "$WORK/gone"
set +e
wait $pid
rc=$?
set -e
[ $rc -eq 4 ] || fail "a folder removed mid-run: exit $rc, expected 4 ($(cat "$WORK/gone.err"))"
grep -qF "its folder is gone" "$WORK/gone.err" || fail "a removed folder is not said: $(cat "$WORK/gone.err")"
echo "ok: a folder removed mid-run -> $(grep 'output failed' "$WORK/gone.err")"

# 5. A blow-up's advice runs as written.
set +e
"$SALTO" run "$S" -o "$WORK/blow" -q --set flow.time.fixed_dt=0.05 --set run.end_time=1 \
  --set run.snapshot_interval=0 --set run.checkpoint_interval=5 2> "$WORK/blow.err"
rc=$?
set -e
[ $rc -eq 3 ] || fail "the blow-up exited $rc, not 3: $(cat "$WORK/blow.err")"
advice=$(grep -o "continue from it with half the step: salto run .*" "$WORK/blow.err" |
  sed 's/^continue from it with half the step: //')
[ -n "$advice" ] || fail "no command in the blow-up's message: $(cat "$WORK/blow.err")"
mkdir -p "$WORK/bin" && ln -sf "$(readlink -f "$SALTO")" "$WORK/bin/salto"
(export PATH="$WORK/bin:$PATH" && eval "$advice -q --set run.steps=5") ||
  fail "the advised command does not run: $advice"
echo "ok: the blow-up's advice runs: $advice"
echo "test_refusals_touch_nothing: every check passed"
