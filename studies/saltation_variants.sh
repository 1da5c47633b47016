#!/usr/bin/env bash
# The log-law saltation validation sweep (five thesis stresses) under the
# model variants whose effect docs/validation/saltation-loglaw.md shows: bed
# roughness law and ks, the Basset initial-slip impulse and reset, the Magnus form. About a minute on 2
# cores. Usage: bash studies/saltation_variants.sh [OUT] (default output/variants)
set -euo pipefail
cd "$(dirname "$0")/.."
S=build/salto
C=cases/saltation_validation.toml
O=${1:-output/variants}
mkdir -p "$O"
run() {
  local name=$1
  shift
  "$S" sweep "$C" -o "$O/$name" -j 2 "$@" > "$O/$name.log" 2>&1
}
run default
run reichardt_shifted --set 'particles.bed.profile="reichardt_shifted"'
run colebrook --set 'particles.bed.profile="colebrook"'
run nikuradse_ks2 --set particles.bed.ks=2.0
run no_initial_slip --set particles.basset.initial_slip=false
run basset_keep --set 'particles.basset.on_collision="keep"'
run magnus_thesis --set 'particles.magnus.form="thesis"'
run thesis_forms --set 'particles.magnus.form="thesis"' --set particles.basset.initial_slip=false
/usr/bin/python3 tools/variants_table.py "$O"/default "$O"/reichardt_shifted "$O"/colebrook \
  "$O"/nikuradse_ks2 "$O"/no_initial_slip "$O"/basset_keep "$O"/magnus_thesis "$O"/thesis_forms
