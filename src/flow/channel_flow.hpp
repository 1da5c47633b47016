#pragma once
// The channel LES: low-storage RK3 (Spalart, Moser & Rogers 1991) with the
// wall-normal viscous term Crank-Nicolson, a projection every substep, and
// constant pressure-gradient or constant flow-rate driving. Channel units:
// h = 1, u_tau = 1 nominal, nu = 1/Re_tau.
#include <memory>
#include <mpi.h>
#include <optional>
#include <string>

#include "core/case_file.hpp"
#include "core/grid.hpp"
#include "core/phase_timers.hpp"
#include "flow/eddy_viscosity.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/pressure_solver.hpp"
#include "flow/roughness_forcing.hpp"
#include "flow/wall_normal_diffusion.hpp"
#include "flow/xz_discretisation.hpp"
#include "flow/xz_scheme.hpp"

namespace salto {

enum class Driving { PressureGradient, FlowRate };

struct FlowParams {
  double re_tau = 590.0;
  WallCondition bottom = WallCondition::NoSlip, top = WallCondition::NoSlip;
  double cfl = 1.0, dt_max = 0.01, fixed_dt = 0.0;
  bool implicit_y_diffusion = true;
  Driving driving = Driving::PressureGradient;
  double u_bulk_target = 0.0;
  bool sgs = true;
  SgsParams eddy_viscosity;        // when sgs
  RoughnessParams roughness;       // the bed's parametric roughness layer (off by default)
  XzScheme scheme = XzScheme::Fd2; // the x and z differences (flow.scheme)
  std::string pressure_solver = "fft";
  std::string petsc_options;
  [[nodiscard]] double nu() const { return 1.0 / re_tau; }
};

FlowParams flow_params_from_case(const CaseFile& c);
// Why the flow's x-z scheme cannot run with its other settings ("" when it can):
// a non-fd2 scheme needs the fft pressure solver (every SGS model reads its
// strain rates).
std::string scheme_conflict(const FlowParams& p);
GridSpec grid_spec_from_case(const CaseFile& c);
// Dean's correlation Re_tau = 0.09 Re_b^0.88, as U_b/u_tau.
double dean_bulk_velocity(double re_tau);

class ChannelFlow {
public:
  ChannelFlow(const ChannelGrid& g, const FlowParams& p, MPI_Comm comm);

  void step(); // one RK3 step with the adaptive (or fixed) dt
  void step_with_dt(double dt);
  // Makes the current velocity divergence-free after the step (source terms
  // added to it); its pressure and flow-rate drive count towards the last step.
  void project();
  void apply_boundary_conditions();

  [[nodiscard]] double stable_dt() const;
  [[nodiscard]] double cfl_number(double dt) const;
  [[nodiscard]] double bulk_velocity() const;
  [[nodiscard]] double wall_shear() const; // nu dU/dy, averaged over the no-slip walls
  // max |D u| over the grid, D the divergence of the flow's scheme.
  [[nodiscard]] double max_divergence() const;
  [[nodiscard]] double last_dt() const { return last_dt_; }
  [[nodiscard]] double last_cfl() const { return last_cfl_; }
  // What the next step takes over from the last one besides the state: its dt
  // and CFL, and the eddy viscosity's largest rate (stable_dt's diffusion
  // bound). A checkpoint keeps them, so a continued run steps as the first did.
  [[nodiscard]] std::vector<double> step_memory() const;
  void restore_step_memory(const std::vector<double>& memory); // InputError if not 3 values
  FlowState& state() { return state_; }
  [[nodiscard]] const FlowState& state() const { return state_; }
  [[nodiscard]] const ChannelGrid& grid() const { return g_; }
  [[nodiscard]] const FlowParams& params() const { return p_; }
  [[nodiscard]] const Field3* nu_t() const { return sgs_ ? &sgs_->nu_t() : nullptr; }
  [[nodiscard]] const PressureSolver& pressure_solver() const { return xz_->pressure_solver(); }
  [[nodiscard]] const RoughnessForcing* roughness() const {
    return roughness_ ? &*roughness_ : nullptr;
  }
  PhaseTimers& timers() { return timers_; }
  [[nodiscard]] const PhaseTimers& timers() const { return timers_; }
  [[nodiscard]] MPI_Comm comm() const { return comm_; }

private:
  void substep(int k, double dt);
  // slot: the RK substep 0-2, or 3 for the projection after the step.
  void pressure_projection(double dt_k, int slot);
  void hold_flow_rate();

  const ChannelGrid& g_;
  FlowParams p_;
  MPI_Comm comm_;
  FlowState state_;
  MomentumRhs n_prev_; // N of the last substep
  Field3 phi_;         // the step's pressure while a projection after the step runs
  PhaseTimers timers_;
  std::unique_ptr<XzDiscretisation> xz_; // how x and z are differenced (flow.scheme)
  std::optional<EddyViscosity> sgs_;
  std::optional<RoughnessForcing> roughness_;
  WallNormalDiffusion wall_diffusion_;
  double last_dt_ = 0.0, last_cfl_ = 0.0;
  double flow_rate_shift_ = 0.0; // uniform u added this step to hold the flow rate
};

} // namespace salto
