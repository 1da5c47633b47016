#include "core/case_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace salto {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

KeySpec integer(std::string key, long long def, double lo, double hi, std::string doc) {
  return {std::move(key), KeyKind::Integer, toml::value(def), lo, hi, {}, std::move(doc)};
}
KeySpec real(std::string key, double def, double lo, double hi, std::string doc) {
  return {std::move(key), KeyKind::Float, toml::value(def), lo, hi, {}, std::move(doc)};
}
KeySpec boolean(std::string key, bool def, std::string doc) {
  return {std::move(key), KeyKind::Boolean, toml::value(def), -inf, inf, {}, std::move(doc)};
}
KeySpec text(std::string key, std::string def, std::vector<std::string> choices, std::string doc) {
  return {std::move(key),     KeyKind::String, toml::value(std::move(def)), -inf, inf,
          std::move(choices), std::move(doc)};
}

// The keys of the run: its length, schedules, restart and seed.
std::vector<KeySpec> run_keys() {
  return {
      text("case.name", "", {}, "name of the run; default: the case file's stem"),
      integer("run.steps", 1000000000, 0, inf, "cap on flow time steps"),
      real("run.end_time", 1e30, 0, inf, "simulated time to stop at, in h/u_tau"),
      real("run.progress_interval_s", 1.0, 0, inf, "seconds of wall time between progress lines"),
      integer("run.checkpoint_interval", 0, 0, inf,
              "steps between checkpoints (0: only at the end): flow steps in an LES, particle "
              "steps in a log-law or still-water run, stored intervals in a replay"),
      real("run.checkpoint_wall_interval", 0.0, 0, inf,
           "minutes of wall time between checkpoints (0: none by the clock)"),
      integer("run.history_interval", 10, 0, inf,
              "steps between rows of history.csv (bulk velocity, wall Re_tau; 0: none)"),
      text("run.restart", "", {},
           "checkpoint to continue the same run from: only end times, output and checkpoint "
           "schedules and progress may change (empty: a new run)"),
      boolean("run.write_fields", true, "write the final velocity and pressure as HDF5 + XDMF"),
      integer("run.seed", 12345, 0, inf, "seed of the random initial perturbations"),
  };
}

// The keys of the LES: grid, walls, time step, scheme, pressure, drive, SGS, roughness.
std::vector<KeySpec> flow_keys() {
  return {
      text("flow.mode", "les", {"les", "replay", "loglaw", "quiescent"},
           "flow the particles see: live channel LES, replay of stored LES fields, log-law "
           "mean profile over the rough bed, or still water"),
      real("flow.re_tau", 590.0, 1e-3, 1e5, "friction Reynolds number u_tau h / nu"),
      integer("flow.grid.nx", 120, 4, 1 << 14, "cells in x (streamwise)"),
      integer("flow.grid.ny", 110, 4, 1 << 14, "cells in y (wall-normal)"),
      integer("flow.grid.nz", 100, 2, 1 << 14, "cells in z (spanwise)"),
      real("flow.grid.lx", 2.0 * M_PI, 1e-6, inf, "domain length in x, in h"),
      real("flow.grid.lz", M_PI, 1e-6, inf, "domain width in z, in h"),
      real("flow.grid.first_cell_dy_plus", 1.0, 0, inf,
           "target height of the wall cells in wall units (0: uniform y)"),
      text("flow.walls.bottom", "no_slip", {"no_slip", "free_slip"}, "bottom wall condition"),
      text("flow.walls.top", "no_slip", {"no_slip", "free_slip"}, "top wall condition"),
      real("flow.time.cfl", 1.0, 1e-6, 3.0,
           "convective CFL target of the adaptive step (sum over i of abs(u_i)/dx_i; "
           "studies/cfl_study.sh)"),
      real("flow.time.dt_max", 0.01, 1e-12, inf, "largest time step, in h/u_tau"),
      real("flow.time.fixed_dt", 0.0, 0, inf, "fixed time step (0: adaptive from the CFL)"),
      boolean("flow.time.implicit_y_diffusion", true,
              "Crank-Nicolson for the wall-normal viscous term"),
      text("flow.scheme", "fd2", {"fd2", "spectral", "compact6"},
           "x and z differences: second order, Fourier pseudo-spectral with the 2/3 rule, or "
           "sixth-order staggered compact (Lele 1992); y stays second order (docs/numerics.md)"),
      text("flow.pressure.solver", "fft", {"fft", "petsc"}, "pressure Poisson solver"),
      text("flow.pressure.petsc_options", "-ksp_type cg -ksp_rtol 1e-12", {},
           "PETSc options for the petsc solver (-ksp_*, -pc_*)"),
      text("flow.driving.mode", "pressure_gradient", {"pressure_gradient", "flow_rate"},
           "constant mean pressure gradient (fixes Re_tau) or constant flow rate"),
      real("flow.driving.u_bulk", 0.0, 0, inf,
           "bulk velocity target for flow_rate, in u_tau (0: Dean's correlation)"),
      text("flow.sgs.model", "smagorinsky", {"smagorinsky", "wale", "dynamic", "none"},
           "subgrid-scale model: Smagorinsky with van Driest damping, WALE, or dynamic "
           "Smagorinsky (Germano-Lilly, averaged over wall-parallel planes)"),
      real("flow.sgs.cs", 0.1, 0, 1, "Smagorinsky constant"),
      real("flow.sgs.cw", 0.325, 0, 2, "WALE constant C_w"),
      real("flow.sgs.a_plus", 26.0, 1e-6, inf, "van Driest damping constant A+"),
      real("flow.roughness.height", 0.0, 0, 0.5,
           "crest height of the parametric roughness layer at each wall, in h (0: smooth)"),
      real("flow.roughness.alpha", 0.0, 0, 1e6,
           "drag factor of the roughness layer, -alpha |u_i| u_i, in 1/h (0: smooth)"),
  };
}

// The keys of where the flow starts and what it keeps: initial field, statistics, snapshots,
// replay.
std::vector<KeySpec> flow_input_keys() {
  return {
      text("flow.init.type", "turbulent", {"turbulent", "laminar", "rest", "state"},
           "initial condition: Reichardt profile + streaks and noise, laminar parabola, rest, "
           "or the checkpoint flow.init.file interpolated onto this grid"),
      text("flow.init.file", "", {},
           "checkpoint of the same box on any grid, for flow.init.type = \"state\" (e.g. a "
           "flow developed on a coarse grid)"),
      real("flow.init.amplitude", 0.15, 0, 10,
           "perturbation amplitude relative to the centreline velocity"),
      real("flow.stats.start_time", 0.0, 0, inf,
           "simulated time (h/u_tau) after which statistics are averaged"),
      integer("flow.stats.interval", 5, 1, inf, "steps between statistics samples"),
      integer("run.snapshot_interval", 0, 0, inf,
              "flow steps between velocity snapshots in snapshots.h5, for replay (0: none)"),
      text("flow.replay.file", "", {},
           "snapshots.h5 of an earlier LES, or an OpenFOAM case folder (ASCII U and C), for "
           "flow.mode = \"replay\""),
      real("flow.replay.openfoam_u_tau", 0.0, 0, inf,
           "friction velocity of an OpenFOAM case, in its units (m/s): velocities become "
           "u/u_tau, times t u_tau/h"),
      real("flow.replay.openfoam_h", 1.0, 1e-12, inf,
           "channel half-height of an OpenFOAM case, in its units (m)"),
      // Particles (units: d, u*, d/u*).
  };
}

// The keys of the grains: how many, where, which physics, their material.
std::vector<KeySpec> grain_keys() {
  return {
      integer("particles.count", 0, 0, 1e8, "number of grains (0: no particles)"),
      text("particles.model", "salto", {"salto", "thesis"},
           "the grain model's choices: salto's keys as given, or every choice the 2017 thesis "
           "states (drag Reynolds number from the settling speed, the Basset integrand of the "
           "grain's acceleration from each flight's start, its Magnus, e = 0.65, f = 0.1, C_m "
           "= 0.5, C_L = 0.2, 10 jumps discarded; docs/numerics.md), which a case may not "
           "contradict"),
      real("particles.grains_per_area", 0.0, 0, 1.1547,
           "grains per d^2 of bed, instead of particles.count: the count is this times the "
           "footprint they are seeded on (the channel's floor in an LES, else particles.lx x lz); "
           "0: particles.count gives it"),
      real("particles.release_time", 0.0, 0, inf,
           "flow time (h/u_tau) at which grains are released into a live LES"),
      {"particles.forces",
       KeyKind::StringList,
       toml::value(toml::array{"weight", "drag", "lift", "basset", "magnus", "added_mass",
                               "fluid_acceleration"}),
       -inf,
       inf,
       {"weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"},
       "forces on the grains; those left out are not computed"},
      boolean("particles.spin", true, "integrate the grain spin (Yamamoto rotational drag)"),
      boolean("particles.collisions", false, "binary grain-grain collisions"),
      text("particles.interpolation", "trilinear", {"trilinear", "cubic"},
           "how grains read the LES velocity: trilinear, or cubic Lagrange (4th order)"),
      text("particles.sample_precision", "double", {"double", "single"},
           "precision of the flow copy grains read: double, or single (half the bytes; "
           "trilinear interpolation only)"),
      boolean("particles.two_way", false,
              "give the grains' fluid impulses back to a live LES (two-way coupling)"),
      real("particles.tau_ratio", 1.79, 0, 1e3, "bed stress tau*/tau*c"),
      real("particles.tau_c", 0.032, 1e-6, 10, "critical Shields number tau*c"),
      real("particles.rp", 0.0, 0, 1e6,
           "particle Reynolds number sqrt(R g d) d/nu (0: from diameter, nu and gravity)"),
      real("particles.diameter", 0.69e-3, 1e-9, 1, "grain diameter d in m (when rp = 0)"),
      real("particles.nu", 1.0e-6, 1e-12, 1, "kinematic viscosity in m^2/s (when rp = 0)"),
      real("particles.gravity", 9.81, 1e-6, 1e3, "gravity in m/s^2 (when rp = 0)"),
      real("particles.r", 1.65, 1e-6, 1e4, "submerged specific gravity R = rho_s/rho - 1"),
      real("particles.restitution", 0.65, 0, 1, "restitution coefficient e (bed and grains)"),
      real("particles.friction", 0.10, 0, 10, "friction coefficient f (bed and grains)"),
      real("particles.c_m", 0.5, 0, 10, "added-mass coefficient"),
      real("particles.c_l", 0.2, 0, 10, "lift coefficient"),
      text("particles.drag_reynolds", "slip", {"slip", "settling"},
           "the drag coefficient's Reynolds number: from the slip speed at each instant, or "
           "held at the grain's settling velocity in still fluid"),
  };
}

// The keys of the grains' step, box, seeding, bed, Basset, Magnus and statistics.
std::vector<KeySpec> grain_run_keys() {
  return {
      real("particles.dt", 0.02, 1e-9, 10, "particle time step in d/u*"),
      real("particles.end_time", 1000.0, 0, 1e12, "particle run length in d/u*"),
      real("particles.lx", 255.0, 1, 1e9, "bed footprint in x, in d (thesis: 2 pi h)"),
      real("particles.lz", 127.5, 1, 1e9, "bed footprint in z, in d (thesis: pi h)"),
      real("particles.seed_height", 1.0, 0.5, 1e6, "grains start at random heights up to this (d)"),
      real("particles.seed_floor", 0.5, 0.5, 1e6, "... and from this height up (d)"),
      real("particles.launch_u", 4.5, -1e3, 1e3, "launch (and relaunch) velocity u, in u*"),
      real("particles.launch_v", 1.5, 0, 1e3, "launch (and relaunch) velocity v, in u*"),
      real("particles.rest_speed", 0.05, 0, 1e3,
           "a rebound slower than this (u*) leaves the grain resting on the bed"),
      real("particles.rest_time", 0.0, 0, 1e9, "time (d/u*) a resting grain waits to relaunch"),
      integer("particles.audit_interval", 0, 0, 1e9,
              "steps between integrity checks of the grains (none below the bed, no "
              "overlaps, collisions gain no energy; summary.json particles.audit); 0: none"),
      real("particles.bed.pocket_angle", 30.0, 0, 89,
           "largest tilt of the bed's normal at an impact (deg): of a bed sphere, or of the plane"),
      text("particles.bed.model", "spheres", {"spheres", "tilted_plane"},
           "the bed an impact meets: fixed spheres of the grain's size hit where the grain's "
           "disk falls, or a plane tilted about the spanwise axis by an angle drawn uniformly "
           "within the pocket angle (Sekine & Kikkawa 1992)"),
      real("particles.bed.virtual_origin", 0.25, 0, 1,
           "depth of the log-law origin below the bed crests, in d"),
      real("particles.bed.ks", 1.0, 0, 20, "equivalent sand roughness of the bed, in d"),
      text("particles.bed.profile", "nikuradse", {"nikuradse", "colebrook", "reichardt_shifted"},
           "log-law mean flow over the bed: the rough log law with Nikuradse's or a Colebrook-type "
           "roughness function, or the first version's shifted Reichardt profile"),
      integer("particles.basset.window", 32, 1, 1e6, "steps integrated exactly in the history"),
      text("particles.basset.method", "window_tail", {"window_tail", "full"},
           "O(1) window plus exponential tail, or the full O(n) quadrature"),
      text("particles.basset.on_collision", "reset", {"reset", "keep", "wet_restitution"},
           "what a bed or grain impact does to the history: restart it (with the initial-slip "
           "term if initial_slip), keep it through the impact (the impact's velocity jump in the "
           "integrand), or restart it without the initial-slip term and take the normal "
           "restitution wet, e exp(-35/St) at the impact Stokes number (e then the dry one)"),
      text("particles.basset.integrand", "slip", {"slip", "grain_acceleration"},
           "what the history integrates: the slip's rate d(u_f - u_p)/dt (Maxey-Riley), or the "
           "grain's acceleration du_p/dt alone (the thesis's eqs. 10-11)"),
      boolean("particles.basset.initial_slip", false,
              "include w(t0)/sqrt(t - t0) after a (re)start of the history, the impulsively "
              "started sphere (not with on_collision = \"wet_restitution\"); off: the "
              "restitution, measured in water, holds the fluid's part of an impact"),
      text("particles.magnus.form", "vector", {"vector", "thesis"},
           "Magnus as (3/4) omega_r x u_r, or the thesis's eq. 10 (vertical only: (3/4) mag(u_r) "
           "omega_r,z)"),
      integer("particles.trace_count", 0, 0, 1e6,
              "grains 0..N-1 whose state goes to trajectories.csv every sample interval"),
      integer("particles.seed", 2017, 0, inf, "random seed of the bed and the initial positions"),
      integer("particles.stats.discard_jumps", 10, 0, inf, "first jumps of each grain left out"),
      real("particles.stats.sample_interval", 0.1, 1e-9, 1e9,
           "d/u* between samples of the dispersion statistics"),
      integer("particles.stats.max_lag", 1000, 2, 1e7, "longest dispersion lag, in samples"),
      integer("particles.stats.origin_every", 50, 1, 1e7, "samples between dispersion origins"),
      real("particles.stats.local_max", 0.5, 0, 1e3,
           "local range ends at this fraction of the mean jump duration"),
      real("particles.stats.intermediate_min", 4.0, 0, 1e6,
           "intermediate range starts at this many mean jump durations"),
  };
}

} // namespace

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = [] {
    std::vector<KeySpec> all;
    for (auto part : {run_keys(), flow_keys(), flow_input_keys(), grain_keys(), grain_run_keys()})
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return schema;
}

const KeySpec* find_key_spec(const std::string& dotted_key) {
  for (const auto& spec : case_schema())
    if (spec.key == dotted_key) return &spec;
  return nullptr;
}

std::string describe_expected(const KeySpec& spec) {
  std::string what;
  switch (spec.kind) {
  case KeyKind::Integer:
    what = "an integer";
    break;
  case KeyKind::Float:
    what = "a number";
    break;
  case KeyKind::Boolean:
    what = "true or false";
    break;
  case KeyKind::String:
    what = "a string";
    break;
  case KeyKind::StringList:
    what = "a list of strings";
    break;
  }
  auto number = [&](double x) {
    if (spec.kind == KeyKind::Integer) return std::to_string(static_cast<long long>(x));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  const bool lo = std::isfinite(spec.min), hi = std::isfinite(spec.max);
  if (lo && hi)
    what += " in [" + number(spec.min) + ", " + number(spec.max) + "]";
  else if (lo)
    what += " >= " + number(spec.min);
  else if (hi)
    what += " <= " + number(spec.max);
  if (!spec.choices.empty()) {
    what += " from {";
    for (std::size_t i = 0; i < spec.choices.size(); ++i)
      what += (i ? ", " : "") + spec.choices[i];
    what += "}";
  }
  return what;
}

namespace {
// Levenshtein distance: insertions, deletions and substitutions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
} // namespace

std::string nearest_key(const std::string& unknown, const std::string& prefix) {
  constexpr std::size_t kLongestKeyLike = 200; // far longer than any key: no key is near it
  if (unknown.size() > kLongestKeyLike) return "";
  const KeySpec* best = nullptr;
  std::size_t best_distance = unknown.size() / 3 + 1;
  for (const auto& spec : case_schema()) {
    if (spec.key.rfind(prefix, 0) != 0) continue;
    const std::size_t d = edit_distance(unknown, spec.key);
    if (d < best_distance) best = &spec, best_distance = d;
  }
  return best ? best->key : "";
}

const std::vector<std::pair<std::string, toml::value>>& grain_model_keys(const std::string& model) {
  // The thesis (../shared/seed): eq. 12's drag Reynolds number from the
  // settling speed; eqs. 10-11's history of the grain's acceleration, from the
  // start of each flight and without an initial-slip term (it says nothing of
  // impacts); eq. 10's Magnus; e and f of Schmeeckle et al. (2001), Table 2-2;
  // C_m and C_L of section 2.3; the first 10 jumps discarded (section 3.1).
  static const std::vector<std::pair<std::string, toml::value>> thesis = {
      {"particles.drag_reynolds", toml::value("settling")},
      {"particles.basset.integrand", toml::value("grain_acceleration")},
      {"particles.basset.on_collision", toml::value("reset")},
      {"particles.basset.initial_slip", toml::value(false)},
      {"particles.magnus.form", toml::value("thesis")},
      {"particles.restitution", toml::value(0.65)},
      {"particles.friction", toml::value(0.1)},
      {"particles.c_m", toml::value(0.5)},
      {"particles.c_l", toml::value(0.2)},
      {"particles.stats.discard_jumps", toml::value(10)},
  };
  static const std::vector<std::pair<std::string, toml::value>> none;
  return model == "thesis" ? thesis : none;
}

} // namespace salto
