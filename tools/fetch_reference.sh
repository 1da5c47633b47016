#!/usr/bin/env bash
# For users outside the salto workspace: fetches the Moser, Kim & Mansour (1999)
# channel profiles into tools/reference_data/mkm1999, where tools/*.py find them
# when neither $SALTO_REFERENCE_DIR nor ../shared/reference exists.
set -euo pipefail
dest="$(cd "$(dirname "$0")" && pwd)/reference_data/mkm1999"
mkdir -p "$dest"
base=${MKM_BASE_URL:-https://turbulence.oden.utexas.edu/data/MKM}
for re in 180 395 590; do
  for kind in means reystress; do
    curl -fsSL "$base/chan$re/profiles/chan$re.$kind" -o "$dest/chan$re.$kind"
  done
done
echo "MKM profiles in $dest"
