#!/bin/bash
# The accuracy-cost ladder: one knob at a time from a base setting, each rung
# scored against the Moser-Kim-Mansour DNS (flow) or the finest setting of
# its knob (particles), against the wall time it costs per simulated unit.
# tools/accuracy_cost.py turns ACCURACY_DIR into accuracy_cost.csv, a table
# (accuracy_cost.md) and a log-log figure (accuracy_cost.png).
#
#   bash studies/accuracy_cost.sh [particles] [interpolation] [flow] [pressure] [schemes]
#
# (no argument: all five). Parts:
#   particles      cases/study_particles.toml in the log-law flow: particle dt,
#                  Basset window, collisions, force set (a salto sweep per knob)
#   interpolation  trilinear against cubic, and trilinear from single-precision
#                  samples: three grain groups in one live Re_tau = 180 LES
#                  (cases/channel180.toml from a developed state)
#   flow           the smooth Re_tau = 590 channel (cases/channel590.toml, the
#                  MKM chan590 case) from a developed state carried onto each
#                  grid (flow.init.type = "state") at the DNS's flow rate: four
#                  grids up to the thesis grid at CFL 1, and on the
#                  FLOW_BASE_GRID the CFL target, SGS model and constant;
#                  FLOW_SETTLE h/u_tau to settle, then FLOW_AVERAGE of statistics
#   pressure       fft against petsc: CG + its x-z multigrid at three
#                  tolerances, CG + GAMG and CG + hypre BoomerAMG at 1e-6:
#                  PRESSURE_STEPS fixed steps from the same state on the
#                  FLOW_BASE_GRID
#   schemes        the x-z scheme: fd2, spectral and compact6 on Re_tau = 180
#                  grids of 32 to 64 points in x and z (cases/channel180.toml from
#                  a developed 180 state, SCHEME180_SETTLE then SCHEME180_AVERAGE
#                  h/u_tau), fd2 and spectral on the 590 thesis grid and fd2 on
#                  the SCHEME_FD2_GRIDS (comma-separated "nx ny nz") as flow rungs
# Environment: SALTO (build/salto), RANKS (2), ACCURACY_DIR (output/accuracy_cost),
# FLOW_STATE (a developed smooth 590 checkpoint, any grid; made with
# studies/develop_state.sh when missing), FLOW_SETTLE (1.0), FLOW_AVERAGE (2.0),
# FLOW_BASE_GRID ("60 56 50"), PRESSURE_STEPS (40).
set -euo pipefail
SALTO=${SALTO:-build/salto}
RANKS=${RANKS:-2}
DIR=${ACCURACY_DIR:-output/accuracy_cost}
FLOW_STATE=${FLOW_STATE:-output/channel590_develop/checkpoint.h5}
FLOW_SETTLE=${FLOW_SETTLE:-1.0}
FLOW_AVERAGE=${FLOW_AVERAGE:-2.0}
FLOW_BASE_GRID=${FLOW_BASE_GRID:-"60 56 50"}
PRESSURE_STEPS=${PRESSURE_STEPS:-40}
MPIRUN=(mpirun --oversubscribe -np "$RANKS")
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(particles interpolation flow pressure schemes)
mkdir -p "$DIR"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)" \
  > "$DIR/machine.txt"
source "$(dirname "$0")/common.sh"

# A sweep of one particle knob: the study scene with a [sweep] table.
particle_knob() { # name, key, values (TOML array)
  local scene="$DIR/particles/$1.toml"
  mkdir -p "$DIR/particles"
  { cat cases/study_particles.toml; printf '\n[sweep]\n"%s" = %s\n' "$2" "$3"; } > "$scene"
  echo "accuracy-cost: particles, $1 = $3"
  "$SALTO" sweep "$scene" -o "$DIR/particles/$1" -j "$RANKS" > "$DIR/particles/$1.log" 2>&1 ||
    { tail -5 "$DIR/particles/$1.log" >&2; exit 1; }
}

run_particles() {
  particle_knob dt particles.dt '[0.08, 0.04, 0.02, 0.01, 0.005]'
  particle_knob basset_window particles.basset.window '[4, 16, 32, 128, 512]'
  particle_knob collisions particles.collisions '[false, true]'
  particle_knob forces particles.forces '[["weight", "drag"],
    ["weight", "drag", "lift", "magnus", "added_mass", "fluid_acceleration"],
    ["weight", "drag", "basset", "magnus", "added_mass", "fluid_acceleration"],
    ["weight", "drag", "lift", "basset", "added_mass", "fluid_acceleration"],
    ["weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"]]'
}

run_interpolation() {
  local out="$DIR/interpolation" state="$DIR/interpolation/state180/checkpoint.h5"
  mkdir -p "$out"
  if [ ! -f "$state" ]; then
    echo "accuracy-cost: developing the Re_tau = 180 channel for the interpolation rung"
    "${MPIRUN[@]}" "$SALTO" run cases/channel180.toml -o "$out/state180" -q \
      --set run.end_time=25 --set run.write_fields=false
  fi
  local t0
  t0=$(checkpoint_time "$state")
  local scene="$out/interpolation.toml"
  { cat cases/channel180.toml
    printf '\n[particles]\ncount = 500\ncollisions = false\ntau_ratio = 2.43\ntau_c = 0.032\n'
    printf 'rp = 73.0\ndt = 0.02\nseed_height = 3.0\n[particles.stats]\ndiscard_jumps = 5\n'
    printf '[[particles.group]]\nname = "trilinear"\ninterpolation = "trilinear"\n'
    printf '[[particles.group]]\nname = "single"\ninterpolation = "trilinear"\n'
    printf 'sample_precision = "single"\n'
    printf '[[particles.group]]\nname = "cubic"\ninterpolation = "cubic"\n'; } > "$scene"
  echo "accuracy-cost: interpolation, trilinear (double, single) and cubic grains in one live LES at Re_tau 180"
  "${MPIRUN[@]}" "$SALTO" run "$scene" -o "$out/run" -q --set 'flow.init.type="state"' \
    --set "flow.init.file=\"$state\"" \
    --set run.end_time="$(py -c "print($t0 + 8.0)")" --set flow.stats.start_time="$t0" \
    --set run.write_fields=false
}

# The developed 590 state every flow rung starts from (made when missing), and its time.
FLOW_T0=""
flow_state() {
  [ -n "$FLOW_T0" ] && return
  [ -f "$FLOW_STATE" ] || bash studies/develop_state.sh cases/channel590.toml "$FLOW_STATE"
  FLOW_T0=$(checkpoint_time "$FLOW_STATE")
}

# The flow rate of the DNS (MKM chan590: U_b+ = 18.65 at Re_tau = 587): each
# grid's wall friction adjusts to it within about an h/u_tau, so its error
# shows as U_bulk+ = U_b/u_tau against 18.65; under the pressure gradient the
# bulk would drift for ~9 h/u_tau after a change of grid.
FLOW_DRIVE=(--set 'flow.driving.mode="flow_rate"' --set flow.driving.u_bulk=18.65)

# A rung whose run finished (summary.json says "ok") is kept, not run again:
# an interrupted ladder goes on where it stopped.
finished() { # folder
  [ -f "$1/summary.json" ] && grep -q '"status": *"ok"' "$1/summary.json" &&
    echo "accuracy-cost: $1 finished before, kept"
}

# One flow rung: the 590 channel from the carried state on a grid, with keys.
flow_rung() { # folder, "nx ny nz", --set ...
  local folder=$1 grid=$2 nx ny nz
  shift 2
  finished "$DIR/flow/$folder" && return
  read -r nx ny nz <<<"$grid"
  local t_stats t_end
  flow_state
  t_stats=$(py -c "print($FLOW_T0 + $FLOW_SETTLE)")
  t_end=$(py -c "print($FLOW_T0 + $FLOW_SETTLE + $FLOW_AVERAGE)")
  echo "accuracy-cost: flow $folder ($nx x $ny x $nz $*)"
  "${MPIRUN[@]}" "$SALTO" run cases/channel590.toml -o "$DIR/flow/$folder" -q \
    --set 'flow.init.type="state"' --set "flow.init.file=\"$FLOW_STATE\"" "${FLOW_DRIVE[@]}" \
    --set flow.grid.nx="$nx" --set flow.grid.ny="$ny" --set flow.grid.nz="$nz" \
    --set run.end_time="$t_end" --set flow.stats.start_time="$t_stats" \
    --set run.snapshot_interval=0 --set run.write_fields=false --set run.checkpoint_interval=0 \
    "$@"
}

run_flow() {
  mkdir -p "$DIR/flow"
  flow_rung grid_48 "48 44 40"
  flow_rung grid_60 "60 56 50"
  flow_rung grid_90 "90 82 76"
  flow_rung grid_120 "120 110 100"
  for cfl in 1.5 2.0 3.0; do
    flow_rung "cfl_$cfl" "$FLOW_BASE_GRID" --set flow.time.cfl="$cfl"
  done
  for model in wale dynamic none; do
    flow_rung "sgs_$model" "$FLOW_BASE_GRID" --set "flow.sgs.model=\"$model\""
  done
  for cs in 0.065 0.13; do
    flow_rung "cs_$cs" "$FLOW_BASE_GRID" --set flow.sgs.cs="$cs"
  done
}

# The x-z schemes (flow.scheme) at equal settings: the Re_tau = 180 channel on
# grids of 32 to 64 points in x and z for fd2, spectral and compact6, from one
# developed 180 state at MKM's flow rate (U_b+ = 15.68); the 590 thesis grid for
# fd2 and spectral, and fd2 on finer x-z grids (SCHEME_FD2_GRIDS), from the 590
# state, scored as the flow rungs are.
SCHEME180_STATE=${SCHEME180_STATE:-$DIR/develop180/checkpoint.h5}
SCHEME180_SETTLE=${SCHEME180_SETTLE:-2.0}
SCHEME180_AVERAGE=${SCHEME180_AVERAGE:-8.0}
SCHEME_FD2_GRIDS=${SCHEME_FD2_GRIDS:-"180 110 150"}
scheme180_rung() { # scheme, points in x and z
  local t0 t_stats t_end
  finished "$DIR/schemes180/$1-$2" && return
  t0=$(checkpoint_time "$SCHEME180_STATE")
  t_stats=$(py -c "print($t0 + $SCHEME180_SETTLE)")
  t_end=$(py -c "print($t0 + $SCHEME180_SETTLE + $SCHEME180_AVERAGE)")
  echo "accuracy-cost: scheme $1 at Re_tau 180 ($2 x 64 x $2)"
  "${MPIRUN[@]}" "$SALTO" run cases/channel180.toml -o "$DIR/schemes180/$1-$2" -q \
    --set 'flow.init.type="state"' --set "flow.init.file=\"$SCHEME180_STATE\"" \
    --set 'flow.driving.mode="flow_rate"' --set flow.driving.u_bulk=15.68 \
    --set flow.grid.nx="$2" --set flow.grid.nz="$2" --set "flow.scheme=\"$1\"" \
    --set run.end_time="$t_end" --set flow.stats.start_time="$t_stats" \
    --set run.snapshot_interval=0 --set run.write_fields=false --set run.checkpoint_interval=0
}

run_schemes() {
  if [ ! -f "$SCHEME180_STATE" ]; then
    DEVELOP_GRID="48 64 48" DEVELOP_TIME=25.0 SALTO=$SALTO RANKS=$RANKS \
      bash studies/develop_state.sh cases/channel180.toml "$SCHEME180_STATE"
  fi
  for scheme in fd2 spectral compact6; do
    for n in 32 48 64; do
      scheme180_rung "$scheme" "$n"
    done
  done
  flow_rung "scheme_fd2-120" "120 110 100"
  flow_rung "scheme_spectral-120" "120 110 100" --set 'flow.scheme="spectral"'
  local grid grids
  IFS=',' read -r -a grids <<<"$SCHEME_FD2_GRIDS"
  for grid in "${grids[@]}"; do
    [ -n "$grid" ] && flow_rung "scheme_fd2-${grid%% *}" "$grid"
  done
}

# Pressure solvers: the same fixed steps from the same state; petsc's velocity
# is scored against fft's.
run_pressure() {
  mkdir -p "$DIR/pressure"
  local nx ny nz
  read -r nx ny nz <<<"$FLOW_BASE_GRID"
  flow_state
  local common=(--set 'flow.init.type="state"' --set "flow.init.file=\"$FLOW_STATE\""
    --set flow.grid.nx="$nx" --set flow.grid.ny="$ny" --set flow.grid.nz="$nz"
    --set run.steps="$PRESSURE_STEPS" --set flow.time.fixed_dt=1e-3
    --set run.write_fields=false --set run.checkpoint_interval=0 "${FLOW_DRIVE[@]}")
  echo "accuracy-cost: pressure fft ($PRESSURE_STEPS steps)"
  "${MPIRUN[@]}" "$SALTO" run cases/channel590.toml -o "$DIR/pressure/fft" -q "${common[@]}"
  for rtol in 1e-4 1e-6 1e-8; do
    echo "accuracy-cost: pressure petsc (x-z multigrid) rtol $rtol"
    "${MPIRUN[@]}" "$SALTO" run cases/channel590.toml -o "$DIR/pressure/multigrid_$rtol" -q \
      "${common[@]}" --set 'flow.pressure.solver="petsc"' \
      --set "flow.pressure.petsc_options=\"-ksp_type cg -ksp_rtol $rtol\""
  done
  echo "accuracy-cost: pressure petsc + GAMG rtol 1e-6"
  "${MPIRUN[@]}" "$SALTO" run cases/channel590.toml -o "$DIR/pressure/gamg_1e-6" -q \
    "${common[@]}" --set 'flow.pressure.solver="petsc"' \
    --set 'flow.pressure.petsc_options="-ksp_type cg -pc_type gamg -ksp_rtol 1e-6"'
  # hypre's BoomerAMG with aggressive coarsening: fewer, cheaper cycles on the stretched grid.
  echo "accuracy-cost: pressure petsc + BoomerAMG rtol 1e-6"
  "${MPIRUN[@]}" "$SALTO" run cases/channel590.toml -o "$DIR/pressure/boomeramg_1e-6" -q \
    "${common[@]}" --set 'flow.pressure.solver="petsc"' \
    --set "flow.pressure.petsc_options=\"-ksp_type cg -pc_type hypre -pc_hypre_type boomeramg \
-pc_hypre_boomeramg_strong_threshold 0.25 -pc_hypre_boomeramg_agg_nl 1 -pc_hypre_boomeramg_P_max 4 \
-ksp_rtol 1e-6\""
}

for part in "${parts[@]}"; do
  case $part in
    particles) run_particles ;;
    interpolation) run_interpolation ;;
    flow) run_flow ;;
    pressure) run_pressure ;;
    schemes) run_schemes ;;
    *) echo "accuracy_cost.sh: unknown part '$part' (particles, interpolation, flow, pressure, schemes)" >&2
       exit 2 ;;
  esac
done
py tools/accuracy_cost.py "$DIR"
