#include "flow/channel_flow.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/halo.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace {
// Spalart, Moser & Rogers (1991) low-storage RK3.
constexpr double rk_gamma[3] = {8.0 / 15.0, 5.0 / 12.0, 3.0 / 4.0};
constexpr double rk_zeta[3] = {0.0, -17.0 / 60.0, -5.0 / 12.0};

WallCondition wall_from(const std::string& s) {
  return s == "free_slip" ? WallCondition::FreeSlip : WallCondition::NoSlip;
}
} // namespace

double dean_bulk_velocity(double re_tau) {
  const double re_bulk = std::pow(re_tau / 0.09, 1.0 / 0.88); // based on 2h and U_b
  return re_bulk / (2.0 * re_tau);
}

std::string scheme_conflict(const FlowParams& p) {
  if (p.scheme == XzScheme::Fd2) return "";
  if (p.pressure_solver != "fft")
    return "its pressure solve is the FFT solver with the scheme's wavenumbers; set "
           "flow.pressure.solver = \"fft\" (the PETSc operator is the second-order one)";
  return "";
}

FlowParams flow_params_from_case(const CaseFile& c) {
  FlowParams p;
  p.re_tau = c.real("flow.re_tau");
  p.bottom = wall_from(c.text("flow.walls.bottom"));
  p.top = wall_from(c.text("flow.walls.top"));
  p.cfl = c.real("flow.time.cfl");
  p.dt_max = c.real("flow.time.dt_max");
  p.fixed_dt = c.real("flow.time.fixed_dt");
  p.implicit_y_diffusion = c.boolean("flow.time.implicit_y_diffusion");
  p.driving =
      c.text("flow.driving.mode") == "flow_rate" ? Driving::FlowRate : Driving::PressureGradient;
  p.u_bulk_target = c.real("flow.driving.u_bulk");
  if (p.driving == Driving::FlowRate && p.u_bulk_target <= 0.0)
    p.u_bulk_target = dean_bulk_velocity(p.re_tau);
  const std::string sgs = c.text("flow.sgs.model");
  p.sgs = sgs != "none";
  p.eddy_viscosity.model = sgs == "wale"      ? SgsModel::Wale
                           : sgs == "dynamic" ? SgsModel::Dynamic
                                              : SgsModel::Smagorinsky;
  p.eddy_viscosity.cs = c.real("flow.sgs.cs");
  p.eddy_viscosity.a_plus = c.real("flow.sgs.a_plus");
  p.eddy_viscosity.cw = c.real("flow.sgs.cw");
  p.roughness.height = c.real("flow.roughness.height");
  p.roughness.alpha = c.real("flow.roughness.alpha");
  p.pressure_solver = c.text("flow.pressure.solver");
  p.petsc_options = c.text("flow.pressure.petsc_options");
  p.scheme = xz_scheme_from_text(c.text("flow.scheme"));
  if (const std::string why = scheme_conflict(p); !why.empty())
    throw InputError(c.where("flow.scheme") + ": key 'flow.scheme' is '" +
                     xz_scheme_name(p.scheme) + "': " + why);
  return p;
}

GridSpec grid_spec_from_case(const CaseFile& c) {
  GridSpec s;
  s.nx = static_cast<int>(c.integer("flow.grid.nx"));
  s.ny = static_cast<int>(c.integer("flow.grid.ny"));
  s.nz = static_cast<int>(c.integer("flow.grid.nz"));
  s.lx = c.real("flow.grid.lx");
  s.lz = c.real("flow.grid.lz");
  const double dy_plus = c.real("flow.grid.first_cell_dy_plus");
  // Above the uniform spacing no tanh grid has that first cell: say so, do not
  // quietly build a uniform one.
  const double uniform_plus = 2.0 * c.real("flow.re_tau") / s.ny;
  if (dy_plus > uniform_plus * (1.0 + 1e-9))
    throw InputError(c.where("flow.grid.first_cell_dy_plus") +
                     ": key 'flow.grid.first_cell_dy_plus' is " + short_number(dy_plus) +
                     "; a grid of ny = " + std::to_string(s.ny) + " at Re_tau " +
                     short_number(c.real("flow.re_tau")) + " has at most " +
                     short_number(uniform_plus) + " (uniform), or 0 for uniform");
  s.stretching =
      dy_plus > 0.0 ? stretching_for_first_cell(s.ny, dy_plus / c.real("flow.re_tau")) : 0.0;
  return s;
}

ChannelFlow::ChannelFlow(const ChannelGrid& g, const FlowParams& p, MPI_Comm comm)
    : g_(g), p_(p), comm_(comm), state_(g), n_prev_(g), phi_(g.nx, g.ny, g.nz_local),
      wall_diffusion_(g, p.bottom, p.top) {
  if (const std::string why = scheme_conflict(p); !why.empty())
    throw InputError(std::string("flow.scheme = ") + xz_scheme_name(p.scheme) + ": " + why);
  xz_ = make_xz_discretisation(g, {p.scheme, p.pressure_solver, p.petsc_options, p.sgs}, comm,
                               timers_);
  if (p.sgs) sgs_.emplace(g, p.eddy_viscosity);
  if (p.roughness.active()) roughness_.emplace(g, p.roughness);
  state_.dpdx_drive = 1.0;
}

void ChannelFlow::apply_boundary_conditions() {
  ScopedTimer t(timers_.slot("boundaries_halo"));
  salto::apply_boundary_conditions(state_, p_.bottom, p_.top, comm_);
}

double ChannelFlow::cfl_number(double dt) const {
  double m = 0.0;
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j) {
      const double idy = 1.0 / g_.dyc(j);
      for (int i = 0; i < g_.nx; ++i) {
        const double c = std::abs(state_.u(i, j, k)) * idx + std::abs(state_.v(i, j, k)) * idy +
                         std::abs(state_.w(i, j, k)) * idz;
        m = std::max(m, c);
        if (std::isnan(c)) m = c;
      }
    }
  return dt * Comm(comm_).max(std::isnan(m) ? HUGE_VAL : m);
}

std::vector<double> ChannelFlow::step_memory() const {
  return {last_dt_, last_cfl_, sgs_ ? sgs_->max_nu_t_over_dx2() : 0.0};
}

void ChannelFlow::restore_step_memory(const std::vector<double>& memory) {
  if (memory.size() != 3) throw InputError("checkpoint: 'step_memory' is not 3 values");
  last_dt_ = memory[0];
  last_cfl_ = memory[1];
  if (sgs_) sgs_->set_max_nu_t_over_dx2(memory[2]);
}

double ChannelFlow::stable_dt() const {
  if (p_.fixed_dt > 0.0) return p_.fixed_dt;
  const double conv = cfl_number(1.0);
  double dt = p_.dt_max;
  if (conv > 0.0) dt = std::min(dt, p_.cfl / conv);
  // Explicit diffusion: RK3 reaches about -2.5 on the real axis. The x-z part
  // scales with the scheme's largest k'^2 (fd2: 4/h^2).
  const double xz_rate = 1.0 / (g_.dx * g_.dx) + 1.0 / (g_.dz * g_.dz);
  const double xz_factor = xz_->diffusion_factor();
  double diff_rate = p_.nu() * xz_rate * xz_factor;
  if (!p_.implicit_y_diffusion) {
    double dy_min = *std::min_element(g_.dy_f.begin(), g_.dy_f.end());
    diff_rate += p_.nu() / (dy_min * dy_min);
  }
  if (sgs_) diff_rate += std::max(xz_factor, 1.0) * Comm(comm_).max(sgs_->max_nu_t_over_dx2());
  dt = std::min(dt, 0.6 / diff_rate);
  // The explicit roughness drag: a real negative rate, well inside RK3's reach.
  if (roughness_) {
    const double rate = Comm(comm_).max(roughness_->max_rate(state_));
    if (rate > 0.0) dt = std::min(dt, 1.0 / rate);
  }
  return dt;
}

double ChannelFlow::bulk_velocity() const {
  double sum = 0.0;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j) {
      double line = 0.0;
      for (int i = 0; i < g_.nx; ++i)
        line += state_.u(i, j, k);
      sum += line * g_.dyc(j);
    }
  return Comm(comm_).sum(sum) / (2.0 * g_.nx * g_.nz);
}

double ChannelFlow::wall_shear() const {
  double bottom = 0.0, top = 0.0;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int i = 0; i < g_.nx; ++i) {
      bottom += state_.u(i, 0, k);
      top += state_.u(i, g_.ny - 1, k);
    }
  const double n = static_cast<double>(g_.nx) * g_.nz;
  bottom = Comm(comm_).sum(bottom) / n * p_.nu() / (0.5 * g_.dyc(0));
  top = Comm(comm_).sum(top) / n * p_.nu() / (0.5 * g_.dyc(g_.ny - 1));
  const bool b = p_.bottom == WallCondition::NoSlip, t = p_.top == WallCondition::NoSlip;
  if (b && t) return 0.5 * (bottom + top);
  if (b) return bottom;
  if (t) return top;
  return 0.0;
}

double ChannelFlow::max_divergence() const {
  return xz_->max_divergence(state_);
}

void ChannelFlow::project() {
  // A projection after the step (the two-way source terms): its pressure acts
  // over the last step, so it is solved for with that dt and added to the
  // step's pressure, and the flow-rate shift it makes enters the drive, as a
  // substep's would.
  apply_boundary_conditions();
  const double dt = last_dt_ > 0.0 ? last_dt_ : 1.0;
  flow_rate_shift_ = 0.0;
  pressure_projection(dt, 3); // state_.p: the increment, phi_: the step's pressure
  const std::size_t n = state_.p.size();
  double* p = state_.p.data();
  const double* before = phi_.data();
  for (std::size_t q = 0; q < n; ++q)
    p[q] += before[q];
  if (p_.driving == Driving::FlowRate) state_.dpdx_drive += flow_rate_shift_ / dt;
}

void ChannelFlow::pressure_projection(double dt_k, int slot) {
  xz_->project(dt_k, slot, state_, phi_);
  if (p_.driving == Driving::FlowRate) hold_flow_rate();
  apply_boundary_conditions();
}

void ChannelFlow::hold_flow_rate() {
  const double shift = p_.u_bulk_target - bulk_velocity();
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j)
      for (int i = 0; i < g_.nx; ++i)
        state_.u(i, j, k) += shift;
  xz_->shift_mean_u(shift);
  flow_rate_shift_ += shift;
}

void ChannelFlow::substep(int k, double dt) {
  const double gamma = rk_gamma[k], zeta = rk_zeta[k];
  const double fraction = gamma + zeta; // alpha_k + beta_k
  const double nu = p_.nu();
  const XzStrain* strain = xz_->prepare_substep(k, state_, sgs_.has_value());
  if (sgs_) {
    ScopedTimer t(timers_.slot("sgs_viscosity"));
    sgs_->update(state_, nu, std::sqrt(std::max(wall_shear(), 1e-30)), comm_, strain);
  }
  // In flow-rate mode `drive` is the last step's gradient; hold_flow_rate adds the rest.
  const RkUpdate c{dt, gamma, zeta, p_.implicit_y_diffusion ? 0.5 * fraction * nu : 0.0,
                   state_.dpdx_drive * fraction};
  const ExplicitTerms terms{nu, !p_.implicit_y_diffusion, sgs_ ? &*sgs_ : nullptr,
                            roughness_ ? &*roughness_ : nullptr};
  xz_->explicit_substep(state_, terms, c, strain, n_prev_);
  if (p_.implicit_y_diffusion) {
    ScopedTimer t(timers_.slot("implicit_diffusion"));
    wall_diffusion_.solve(0.5 * fraction * dt * nu, state_);
  }
  apply_boundary_conditions();
  pressure_projection(fraction * dt, k);
}

void ChannelFlow::step_with_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw NumericalError("time step " + short_number(dt) + " at step " +
                         std::to_string(state_.step) + " (flow has blown up)");
  flow_rate_shift_ = 0.0;
  for (int k = 0; k < 3; ++k)
    substep(k, dt);
  // The mean -dP/dx that held the flow rate over this step.
  if (p_.driving == Driving::FlowRate) state_.dpdx_drive += flow_rate_shift_ / dt;
  state_.time += dt;
  ++state_.step;
  last_dt_ = dt;
  last_cfl_ = cfl_number(dt);
  if (!std::isfinite(last_cfl_) || last_cfl_ > 10.0)
    throw NumericalError("CFL " + short_number(last_cfl_) + " at step " +
                         std::to_string(state_.step) + ", t = " + short_number(state_.time) +
                         ": the flow has blown up; lower flow.time.cfl or flow.time.fixed_dt");
}

void ChannelFlow::step() {
  step_with_dt(stable_dt());
}

} // namespace salto
