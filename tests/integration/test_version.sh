#!/bin/bash
# `salto --version` says what made the binary, and every summary.json carries
# the same block: the version, the commit, the build and the library versions.
source "$(dirname "$0")/common.sh" "$@"
text=$("$SALTO" --version) || fail "salto --version exited $?"
echo "$text"
for want in '^salto [0-9]+\.[0-9]+\.[0-9]+ \(commit ([0-9a-f]{12}(-dirty)?|unknown)\)' \
  '^build: [A-Za-z]+, .*-O' '^flow.scheme: .*fd2' '^flow.pressure.solver: .*fft' \
  '^libraries: MPI .*, PETSc [0-9.]+, HDF5 [0-9.]+, FFTW fftw-3'; do
  grep -Eq "$want" <<< "$text" || fail "--version lacks a line matching '$want'"
done
"$SALTO" run "$SRC/cases/settling.toml" -o "$WORK/run" -q --set run.checkpoint_interval=0
/usr/bin/python3 - "$WORK/run/summary.json" "$text" <<'PY'
import json, sys
build = json.load(open(sys.argv[1]))["build"]
first = sys.argv[2].splitlines()[0]
assert first == f"salto {build['version']} (commit {build['commit']})", (first, build)
for key in ("build_type", "compiler", "flags", "choices", "libraries"):
    assert build.get(key), f"summary.json build.{key} is empty"
PY
echo "version: --version answers; summary.json carries the same build block"
