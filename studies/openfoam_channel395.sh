#!/bin/bash
# OpenFOAM's own LES channel (the channel395 pimpleFoam tutorial of Debian's
# openfoam-examples: 4h x 2h x 2h, 40 x 50 x 30 cells graded toward the walls,
# WALE, bulk velocity held by meanVelocityForce) and salto on the same domain,
# grid (cases/channel395.toml: first cell at the tutorial's y+ = 3.8; salto's
# tanh grading against OpenFOAM's geometric one), SGS model (WALE), flow rate
# and simulated time, both from a developed state, each scored against MKM
# chan395 (tools/compare_mkm.py) with one figure of both profiles.
#
#   bash studies/openfoam_channel395.sh [--quick]
#
# --quick: 200 OpenFOAM time units (1.6 h/u_tau) instead of the tutorial's
# 1000 (7.9 h/u_tau), a few minutes in all. The tutorial starts from its own
# developed field (0/U); salto first develops from its initial condition for
# SALTO_DEVELOP h/u_tau (reported, not counted in the comparison). Installs
# openfoam and openfoam-examples with apt-get when missing. Environment:
# RANKS (2), OPENFOAM_DIR (output/openfoam395), SALTO (build/salto),
# OF_END (OpenFOAM end time, s), SALTO_DEVELOP (10).
set -euo pipefail
cd "$(dirname "$0")/.."
RANKS=${RANKS:-2}
WORK=${OPENFOAM_DIR:-output/openfoam395}
SALTO=${SALTO:-build/salto}
SALTO_DEVELOP=${SALTO_DEVELOP:-10.0}
OF_END=${OF_END:-1000}
[ "${1:-}" = "--quick" ] && OF_END=200
TUTORIAL=/usr/share/doc/openfoam-examples/examples/incompressible/pimpleFoam/LES/channel395
NU=2e-5
UBAR=0.1335 # m/s: the tutorial's bulk velocity (h = 1 m)
source studies/common.sh

if [ ! -d "$TUTORIAL" ] || ! command -v pimpleFoam >/dev/null; then
  echo "run_channel395: installing Debian's openfoam and openfoam-examples"
  DEBIAN_FRONTEND=noninteractive apt-get install -y openfoam openfoam-examples
fi
set +u
# shellcheck disable=SC1091
. /usr/share/openfoam/etc/bashrc 2>/dev/null # (it looks for tools the Debian package leaves out)
set -u

rm -rf "$WORK"
mkdir -p "$WORK"
of="$WORK/openfoam"
cp -r "$TUTORIAL" "$of"
gunzip -f "$of"/0/*.gz
dt=0.2 # s: the tutorial's step
steps=$(py -c "print(round($OF_END / $dt))")
foamDictionary "$of/system/controlDict" -entry endTime -set "$OF_END" >/dev/null
foamDictionary "$of/system/controlDict" -entry writeInterval -set "$steps" >/dev/null
foamDictionary "$of/system/decomposeParDict" -entry numberOfSubdomains -set "$RANKS" >/dev/null
foamDictionary "$of/system/decomposeParDict" -entry coeffs.n -set "(1 1 $RANKS)" >/dev/null
echo "run_channel395: OpenFOAM pimpleFoam, $steps steps of $dt s to t = $OF_END s on $RANKS ranks"
(cd "$of" && blockMesh > log.blockMesh 2>&1 && decomposePar > log.decomposePar 2>&1)
of_start=$(date +%s.%N)
(cd "$of" && mpirun --oversubscribe -np "$RANKS" pimpleFoam -parallel > log.pimpleFoam 2>&1)
of_wall=$(py -c "import time; print(round(time.time() - $of_start, 1))")
(cd "$of" && reconstructPar -latestTime > log.reconstructPar 2>&1 &&
  postProcess -func writeCellCentres -latestTime > log.writeCellCentres 2>&1)
py tools/openfoam_channel.py "$of" "$WORK/openfoam_profiles" --log "$of/log.pimpleFoam" \
  --nu "$NU" --grid 40,50,30 --wall-s "$of_wall"

# salto: the same channel and flow rate, WALE; develop, then the same simulated time.
u_tau_nominal=$(py -c "print(395 * $NU)")
u_bulk=$(py -c "print($UBAR / $u_tau_nominal)")
span=$(py -c "print($OF_END * $u_tau_nominal)") # h/u_tau
keys=(--set 'flow.sgs.model="wale"' --set 'flow.driving.mode="flow_rate"'
  --set flow.driving.u_bulk="$u_bulk" --set run.write_fields=false)
echo "run_channel395: salto, developing for $SALTO_DEVELOP h/u_tau"
mpirun --oversubscribe -np "$RANKS" "$SALTO" run cases/channel395.toml -o "$WORK/salto_develop" -q \
  "${keys[@]}" --set run.end_time="$SALTO_DEVELOP" --set flow.stats.start_time="$SALTO_DEVELOP"
t_end=$(py -c "print($SALTO_DEVELOP + $span)")
echo "run_channel395: salto, $span h/u_tau from the developed state"
mpirun --oversubscribe -np "$RANKS" "$SALTO" run cases/channel395.toml -o "$WORK/salto" -q \
  "${keys[@]}" --set 'flow.init.type="state"' \
  --set "flow.init.file=\"$WORK/salto_develop/checkpoint.h5\"" \
  --set run.end_time="$t_end" --set flow.stats.start_time="$SALTO_DEVELOP"
salto_wall=$(py -c "import json; print(round(json.load(open('$WORK/salto/summary.json'))['timing']['wall_s'], 1))")
develop_wall=$(py -c "import json; print(round(json.load(open('$WORK/salto_develop/summary.json'))['timing']['wall_s'], 1))")

py tools/compare_mkm.py "$WORK/salto" --dns 395 --with "$WORK/openfoam_profiles" \
  --with-label "OpenFOAM pimpleFoam WALE" --png "$WORK/channel395_salto_openfoam.png" \
  | tee "$WORK/scores.md"
{
  echo
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); $RANKS ranks each"
  echo "simulated: $span h/u_tau (OpenFOAM t = 0 to $OF_END s, $steps steps of $dt s)"
  echo "wall: OpenFOAM pimpleFoam $of_wall s; salto $salto_wall s (and $develop_wall s to develop from its initial condition)"
} | tee -a "$WORK/scores.md"
echo "figure: $WORK/channel395_salto_openfoam.png"

# Grains driven by each flow: OpenFOAM continues for REPLAY_STEPS steps writing
# U every REPLAY_EVERY steps (ASCII, with the cell centres), salto for the same
# simulated time storing snapshots as often; the same grains then saltate in a
# replay of each (OpenFOAM's velocity mapped onto salto's grid, in units of the
# u_tau OpenFOAM's pressure gradient gave).
REPLAY_STEPS=${REPLAY_STEPS:-400}
REPLAY_EVERY=${REPLAY_EVERY:-8}
GRAINS=${GRAINS:-500}
GRAIN_TIME=${GRAIN_TIME:-500} # d/u*: the stored period loops (the thesis's method)
echo "run_channel395: the flows for the grains ($REPLAY_STEPS more steps, U every $REPLAY_EVERY)"
replay_end=$(py -c "print($OF_END + $REPLAY_STEPS * $dt)")
foamDictionary "$of/system/controlDict" -entry startFrom -set latestTime >/dev/null
foamDictionary "$of/system/controlDict" -entry endTime -set "$replay_end" >/dev/null
foamDictionary "$of/system/controlDict" -entry writeInterval -set "$REPLAY_EVERY" >/dev/null
foamDictionary "$of/system/controlDict" -entry functions -remove >/dev/null
# The tutorial's starting field (0/U) is no part of the replayed period.
(cd "$of" && rm -rf processor* 0 && decomposePar -latestTime > log.decomposePar2 2>&1 &&
  mpirun --oversubscribe -np "$RANKS" pimpleFoam -parallel > log.pimpleFoam_replay 2>&1 &&
  reconstructPar > log.reconstructPar2 2>&1 && rm -rf processor*)
of_u_tau=$(py -c "import json; print(json.load(open('$WORK/openfoam_profiles/summary.json'))['flow']['u_tau'])")
span_replay=$(py -c "print($REPLAY_STEPS * $dt * $u_tau_nominal)")
salto_dt=$(py -c "print($dt * $u_tau_nominal)")
mpirun --oversubscribe -np "$RANKS" "$SALTO" run cases/channel395.toml -o "$WORK/salto_replay" -q \
  "${keys[@]}" --set 'flow.init.type="state"' --set "flow.init.file=\"$WORK/salto/checkpoint.h5\"" \
  --set run.end_time="$(py -c "print($t_end + $span_replay)")" --set flow.time.fixed_dt="$salto_dt" \
  --set run.snapshot_interval="$REPLAY_EVERY"
grain_keys=(--set flow.mode=replay --set particles.count="$GRAINS" --set particles.collisions=false
  --set particles.end_time="$GRAIN_TIME" --set particles.tau_ratio=2.43 --set particles.rp=73.0
  --set particles.seed_height=3.0 --set particles.stats.discard_jumps=5 --set run.write_fields=false)
"$SALTO" run cases/channel395.toml -o "$WORK/grains_openfoam" -q "${grain_keys[@]}" \
  --set "flow.replay.file=\"$of\"" --set flow.replay.openfoam_u_tau="$of_u_tau"
"$SALTO" run cases/channel395.toml -o "$WORK/grains_salto" -q "${grain_keys[@]}" \
  --set "flow.replay.file=\"$WORK/salto_replay/snapshots.h5\""
py tools/bench_tables.py grains "$WORK" | tee -a "$WORK/scores.md"
