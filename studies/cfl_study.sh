#!/usr/bin/env bash
# What time step the RK3 scheme takes (implicit wall-normal diffusion, explicit
# convection and SGS term): a channel continued from one developed state at each
# CFL target for the same simulated time, scored against MKM. Prints, per
# target: exit code (3: blew up), the largest CFL seen, the mean step,
# ns/cell/step, ns per cell per simulated h/u_tau, and the errors of U_bulk+, the
# rms peaks and L2(U+).
# salto's CFL sums |u|/dx + |v|/dy + |w|/dz; RK3's stability bound for central
# convection is sqrt(3) = 1.73 in that measure.
# Usage: studies/cfl_study.sh [DEVELOP_TIME] [AVERAGE_TIME]   (repository root)
# Environment:
#   CASE         the channel (cases/channel180.toml: 48 x 64 x 48, Smagorinsky)
#   STATE        a developed checkpoint to start from (flow.init.type = "state", any
#                grid and scheme); DEVELOP_TIME is then the settling time after it.
#                Without it the case is developed from its initial condition.
#   CFL_TARGETS  the targets ("1.0 1.3 1.73 2.0 2.4 3.0")
#   AT_ONCE      runs at a time, one rank each (2)
#   CFL_STUDY_DIR the work folder (a new temporary one); extra arguments after the
#                two times are passed to every run (--set key=value)
# The 590 figures of docs/performance.md ("Cost per simulated time"):
#   CASE=cases/channel590.toml STATE=<developed 590 checkpoint> AT_ONCE=1 \
#   CFL_TARGETS="1.0 1.5 2.0" studies/cfl_study.sh 1.0 2.5
set -euo pipefail
develop=${1:-20.0}
average=${2:-15.0}
shift $(($# < 2 ? $# : 2))
scene=${CASE:-cases/channel180.toml}
at_once=${AT_ONCE:-2}
out=${CFL_STUDY_DIR:-$(mktemp -d)}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs);" \
  "1 rank per run, $at_once run(s) at a time; $scene; work folder $out"
if [ -n "${STATE:-}" ]; then
  t0=$(/usr/bin/python3 -c "import h5py, sys; print(float(h5py.File(sys.argv[1])['time'][()]))" "$STATE")
  start=(--set flow.init.type=\"state\" --set "flow.init.file=\"$STATE\"")
else
  t0=0
  if [ ! -f "$out/developed/checkpoint.h5" ]; then
    build/salto run "$scene" -o "$out/developed" -q --set run.end_time="$develop" \
      --set run.write_fields=false "$@"
  fi
  start=(--set 'flow.init.type="state"' --set "flow.init.file=\"$out/developed/checkpoint.h5\"")
fi
t_stats=$(/usr/bin/python3 -c "print($t0 + $develop)")
t_end=$(/usr/bin/python3 -c "print($t0 + $develop + $average)")
read -r -a targets <<< "${CFL_TARGETS:-1.0 1.3 1.73 2.0 2.4 3.0}"
run_one() {
  set +e
  build/salto run "$scene" -o "$out/cfl_$1" -q --set flow.time.cfl="$1" "${start[@]}" \
    --set run.end_time="$t_end" --set flow.stats.start_time="$t_stats" \
    --set run.write_fields=false --set run.checkpoint_interval=0 "${@:2}" > "$out/cfl_$1.log" 2>&1
  echo $? > "$out/cfl_$1.rc"
}
for ((i = 0; i < ${#targets[@]}; i += at_once)); do
  for ((j = i; j < i + at_once && j < ${#targets[@]}; ++j)); do
    run_one "${targets[j]}" "$@" &
  done
  wait
done
echo
echo "| CFL target | exit | max CFL seen | mean dt (h/u_tau) | ns/cell/step | ns/cell per h/u_tau | U_bulk+ | peak u_rms+ | max v_rms+ | max w_rms+ | L2(U+) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for c in "${targets[@]}"; do
  rc=$(cat "$out/cfl_$c.rc")
  if [ "$rc" != 0 ]; then
    echo "| $c | $rc (blew up: $(grep -o 'non-finite[^;]*\|CFL [0-9.e+]*' "$out/cfl_$c.log" | head -1)) | | | | | | | | | |"
    continue
  fi
  /usr/bin/python3 tools/compare_mkm.py "$out/cfl_$c" > /dev/null
  /usr/bin/python3 tools/bench_tables.py cfl "$out/cfl_$c" "$c"
done
