#!/bin/bash
# The manual against the code: docs/case-keys.md's table is what `salto keys`
# prints (the schema), and every link of the manual resolves with no orphan
# under docs/ (tools/check_docs.py).
source "$(dirname "$0")/common.sh" "$@"
page=$SRC/docs/case-keys.md
grep -q '^<!-- generated: ' "$page" || fail "$page: no '<!-- generated: ' line before the table"
sed '1,/^<!-- generated: /d' "$page" > "$WORK/page_keys.md"
"$SALTO" keys > "$WORK/schema_keys.md"
if ! diff -u "$WORK/page_keys.md" "$WORK/schema_keys.md" > "$WORK/keys.diff"; then
  head -40 "$WORK/keys.diff"
  fail "docs/case-keys.md differs from 'salto keys' (make keys-page writes it again)"
fi
/usr/bin/python3 "$SRC/tools/check_docs.py" "$SRC" || fail "the manual has broken links or orphans"
# The check itself must see a broken link and an orphan.
mkdir -p "$WORK/tree/docs"
printf '# x\n\n[gone](docs/missing.md) [here](#x)\n' > "$WORK/tree/README.md"
touch "$WORK/tree/docs/orphan.png"
set +e
report=$(/usr/bin/python3 "$SRC/tools/check_docs.py" "$WORK/tree")
rc=$?
set -e
[ $rc -eq 1 ] || fail "check_docs passed a tree with a broken link (exit $rc)"
grep -q 'missing file: docs/missing.md' <<< "$report" || fail "broken link not reported: $report"
grep -q 'docs/orphan.png: linked from no page' <<< "$report" || fail "orphan not reported: $report"
# ... and a page that tells history: an issue number, a date, who measured when.
mkdir -p "$WORK/history/docs"
printf '# x\n\nFixed in issue 12.\n' > "$WORK/history/README.md"
printf '# y\n\n[x](../README.md) Measured on 2026-12-21 in the morning.\n' > "$WORK/history/docs/page.md"
printf 'Its first run found 40 silent pairs.\n' > "$WORK/report.md"
set +e
report=$(/usr/bin/python3 "$SRC/tools/check_docs.py" "$WORK/history")
rc=$?
pages=$(/usr/bin/python3 "$SRC/tools/check_docs.py" --pages "$WORK/report.md")
pages_rc=$?
set -e
[ $rc -eq 1 ] || fail "check_docs passed pages that tell history (exit $rc): $report"
for why in 'README.md:3: a tracker issue number' 'docs/page.md:3: a date' \
  'docs/page.md:3: a word of who measured when'; do
  grep -qF "$why" <<< "$report" || fail "not reported: $why ($report)"
done
[ $pages_rc -eq 1 ] && grep -qF 'a before/after narrative' <<< "$pages" ||
  fail "check_docs --pages passed a generated report that tells history: $pages"
# The modules' layering (tools/check_layers.py): the tree holds to it, and an
# include against it is caught.
/usr/bin/python3 "$SRC/tools/check_layers.py" "$SRC" || fail "an include crosses the layering"
mkdir -p "$WORK/layers/src/core"
printf '#include "flow/channel_flow.hpp"\n' > "$WORK/layers/src/core/grid.cpp"
set +e
layers=$(/usr/bin/python3 "$SRC/tools/check_layers.py" "$WORK/layers")
layers_rc=$?
set -e
[ $layers_rc -eq 1 ] && grep -qF 'src/core/grid.cpp:1: core includes flow' <<< "$layers" ||
  fail "check_layers passed core including flow: $layers"
echo "docs: case-keys page equals the schema; links, orphans and history checked; layering held"
