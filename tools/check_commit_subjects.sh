#!/usr/bin/env bash
# Commit subjects of at most 72 characters (docs/developer-guide.md, "Commit
# messages"), for every commit since the convention was written down (BASE).
# Skipped where BASE is not in the history (a shallow clone).
set -euo pipefail
BASE=${1:-4d76798}
if ! git rev-parse -q --verify "$BASE^{commit}" > /dev/null; then
  echo "check_commit_subjects: $BASE not in this history; skipped"
  exit 0
fi
long=$(git log --format='%h %s' "$BASE..HEAD" | awk '{ h = $1; $1 = ""; s = substr($0, 2) } length(s) > 72 { print h " (" length(s) "): " s }')
if [ -n "$long" ]; then
  echo "check_commit_subjects: subjects over 72 characters:"
  echo "$long"
  exit 1
fi
echo "check_commit_subjects: $(git rev-list --count "$BASE..HEAD") commit(s) since $BASE, every subject <= 72 characters"
