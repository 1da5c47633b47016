#!/usr/bin/env bash
# What time step the RK3 scheme takes (implicit wall-normal diffusion, explicit
# convection and SGS term): the Re_tau = 180 channel (48 x 64 x 48, Smagorinsky)
# continued from one developed state at each CFL target for the same simulated
# time, scored against MKM. Prints, per target: exit code (3: blew up), the
# largest CFL seen, the mean step, ns/cell/step, ns per cell per simulated
# h/u_tau, and the errors of U_bulk+, the rms peaks and L2(U+).
# salto's CFL sums |u|/dx + |v|/dy + |w|/dz; RK3's stability bound for central
# convection is sqrt(3) = 1.73 in that measure.
# Usage: studies/cfl_study.sh [DEVELOP_TIME] [AVERAGE_TIME]   (repository root)
set -euo pipefail
develop=${1:-20.0}
average=${2:-15.0}
out=${CFL_STUDY_DIR:-$(mktemp -d)}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); 1 rank per run, 2 runs at a time"
if [ ! -f "$out/developed/checkpoint.h5" ]; then
  build/salto run cases/channel180.toml -o "$out/developed" -q --set run.end_time="$develop" \
    --set run.write_fields=false
fi
t_end=$(/usr/bin/python3 -c "print($develop + $average)")
read -r -a targets <<< "${CFL_TARGETS:-1.0 1.3 1.73 2.0 2.4 3.0}"
run_one() {
  set +e
  build/salto run cases/channel180.toml -o "$out/cfl_$1" -q --set flow.time.cfl="$1" \
    --set "run.restart=\"$out/developed/checkpoint.h5\"" --set run.end_time="$t_end" \
    --set flow.stats.start_time="$develop" --set run.write_fields=false \
    --set run.checkpoint_interval=0 > "$out/cfl_$1.log" 2>&1
  echo $? > "$out/cfl_$1.rc"
}
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  run_one "${targets[i]}" &
  [ $((i + 1)) -lt ${#targets[@]} ] && run_one "${targets[i + 1]}" &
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
