# Shared setup of the integration tests: $1 salto, $2 compare_checkpoints, $3 source dir,
# $4 hold_file_semaphore.
set -euo pipefail
SALTO=$1
COMPARE=$2
SRC=$3
HOLD_SEMAPHORE=${4:-}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
MPIRUN="mpirun --oversubscribe --allow-run-as-root"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# A small turbulent channel: a few steps of it exercise every term of the step.
SMALL=(--set flow.grid.nx=16 --set flow.grid.ny=24 --set flow.grid.nz=16
       --set flow.time.fixed_dt=0.002 --set run.write_fields=false --set run.checkpoint_interval=0
       --set flow.stats.start_time=0.0 -q)
CASE=$SRC/cases/channel180.toml
fail() { echo "FAIL: $*"; exit 1; }
# Bad input: `salto run ARGS -o $OUT -q` exits 2 with a message naming TEXT and
# leaves the output folder (holding only a sentinel) as it was: no other
# file, hidden ones included, and the sentinel's text unchanged.
OUT=$WORK/out
mkdir -p "$OUT"
echo "keep me" > "$OUT/sentinel"
expect_bad() { # description, expected text, args...
  local what=$1 text=$2
  shift 2
  set +e
  msg=$("$SALTO" run "$@" -o "$OUT" -q 2>&1)
  rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$what: exit code $rc, expected 2 ($msg)"
  grep -qF -- "$text" <<<"$msg" || fail "$what: message '$msg' does not name '$text'"
  [ "$(ls -A "$OUT")" = "sentinel" ] && [ "$(cat "$OUT/sentinel")" = "keep me" ] ||
    fail "$what: output folder changed"
  echo "ok: $what -> $msg"
}
