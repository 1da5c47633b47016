#include "core/case_schema.hpp"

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
KeySpec text(std::string key, std::string def, std::vector<std::string> choices,
             std::string doc) {
  return {std::move(key), KeyKind::String, toml::value(std::move(def)), -inf, inf,
          std::move(choices), std::move(doc)};
}
} // namespace

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = {
      text("case.name", "", {}, "name of the run; default: the case file's stem"),
      integer("run.steps", 1000000000, 0, inf, "cap on flow time steps"),
      real("run.end_time", 1e30, 0, inf, "simulated time to stop at, in h/u_tau"),
      real("run.progress_interval_s", 1.0, 0, inf, "seconds of wall time between progress lines"),
      integer("run.checkpoint_interval", 0, 0, inf,
              "steps between checkpoints (0: only at the end)"),
      text("run.restart", "", {}, "checkpoint file to start from (empty: initial condition)"),
      boolean("run.write_fields", true, "write the final velocity and pressure as HDF5 + XDMF"),
      integer("run.seed", 12345, 0, inf, "seed of the random initial perturbations"),
      text("flow.mode", "les", {"les"}, "flow model (les: the channel LES)"),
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
      real("flow.time.cfl", 1.0, 1e-6, 1.7, "convective CFL target of the adaptive time step"),
      real("flow.time.dt_max", 0.01, 1e-12, inf, "largest time step, in h/u_tau"),
      real("flow.time.fixed_dt", 0.0, 0, inf, "fixed time step (0: adaptive from the CFL)"),
      boolean("flow.time.implicit_y_diffusion", true,
              "Crank-Nicolson for the wall-normal viscous term"),
      text("flow.pressure.solver", "fft", {"fft", "petsc"}, "pressure Poisson solver"),
      text("flow.pressure.petsc_options", "-ksp_type cg -pc_type gamg -ksp_rtol 1e-12", {},
           "PETSc options for the petsc solver (-ksp_*, -pc_*)"),
      text("flow.driving.mode", "pressure_gradient", {"pressure_gradient", "flow_rate"},
           "constant mean pressure gradient (fixes Re_tau) or constant flow rate"),
      real("flow.driving.u_bulk", 0.0, 0, inf,
           "bulk velocity target for flow_rate, in u_tau (0: Dean's correlation)"),
      text("flow.sgs.model", "smagorinsky", {"smagorinsky", "none"}, "subgrid-scale model"),
      real("flow.sgs.cs", 0.1, 0, 1, "Smagorinsky constant"),
      real("flow.sgs.a_plus", 26.0, 1e-6, inf, "van Driest damping constant A+"),
      text("flow.init.type", "turbulent", {"turbulent", "laminar", "rest"},
           "initial condition: Reichardt profile + streaks and noise, laminar parabola, or rest"),
      real("flow.init.amplitude", 0.15, 0, 10,
           "perturbation amplitude relative to the centreline velocity"),
      real("flow.stats.start_time", 0.0, 0, inf,
           "simulated time (h/u_tau) after which statistics are averaged"),
      integer("flow.stats.interval", 5, 1, inf, "steps between statistics samples"),
  };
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
  case KeyKind::Integer: what = "an integer"; break;
  case KeyKind::Float: what = "a number"; break;
  case KeyKind::Boolean: what = "true or false"; break;
  case KeyKind::String: what = "a string"; break;
  case KeyKind::StringList: what = "a list of strings"; break;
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

} // namespace salto
