# Each class of bad input exits 2 with a message naming the key, and leaves
# the output folder as it was.
source "$(dirname "$0")/common.sh"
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
  [ "$(ls "$OUT")" = "sentinel" ] || fail "$what: output folder changed"
  echo "ok: $what -> $msg"
}
printf '[flow]\nre_taux = 10.0\n' > "$WORK/unknown.toml"
expect_bad "unknown key" "flow.re_taux" "$WORK/unknown.toml"
printf '[flow.grid]\nnx = "many"\n' > "$WORK/type.toml"
expect_bad "wrong type" "flow.grid.nx" "$WORK/type.toml"
expect_bad "out of range" "flow.time.cfl" "$CASE" --set flow.time.cfl=9.0
expect_bad "bad choice" "flow.pressure.solver" "$CASE" --set flow.pressure.solver=magic
expect_bad "missing case file" "not found" "$WORK/none.toml"
expect_bad "missing restart" "run.restart" "$CASE" --set 'run.restart="/nonexistent.h5"'
printf '[flow\n' > "$WORK/syntax.toml"
expect_bad "syntax error" "not valid TOML" "$WORK/syntax.toml"
expect_bad "odd nx" "flow.grid.nx" "$CASE" --set flow.grid.nx=15
# check validates without writing anything
"$SALTO" check "$CASE" | grep -q ok || fail "check rejected a good case"
set +e; "$SALTO" check "$WORK/unknown.toml" >/dev/null 2>&1; rc=$?; set -e
[ $rc -eq 2 ] || fail "check of a bad case exited $rc"
echo "1 passed, 0 failed"
