# No silent no-ops: every schema key in every flow mode is refused, warned
# about (changing nothing), or changes the results (no_silent_keys.py).
source "$(dirname "$0")/common.sh"
/usr/bin/python3 "$SRC/tests/integration/no_silent_keys.py" "$SALTO" "$SRC" "$WORK" ||
  fail "a key is a silent no-op, or warned about while it acts"
echo "test_no_silent_keys: every check passed"
