#pragma once
// The second-order staggered x-z differences (flow.scheme = "fd2"): the
// explicit terms and the RK update in one fused pass over memory
// (fused_explicit_substep), and the projection D, solve, G with any pressure
// solver (FFT or PETSc).
#include "flow/xz_discretisation.hpp"

namespace salto {

class Fd2Discretisation final : public XzDiscretisation {
public:
  Fd2Discretisation(const ChannelGrid& g, std::unique_ptr<PressureSolver> pressure, MPI_Comm comm,
                    PhaseTimers& timers);

  [[nodiscard]] double diffusion_factor() const override { return 1.0; }
  [[nodiscard]] double max_divergence(const FlowState& s) const override;
  const XzStrain* prepare_substep(int, const FlowState&, bool) override { return nullptr; }
  void explicit_substep(FlowState& s, const ExplicitTerms& terms, const RkUpdate& c,
                        const XzStrain* strain, MomentumRhs& n_prev) override;
  void project(double dt_k, int slot, FlowState& s, Field3& step_p) override;
  void shift_mean_u(double) override {}
  [[nodiscard]] const PressureSolver& pressure_solver() const override { return *pressure_; }

private:
  const ChannelGrid& g_;
  std::unique_ptr<PressureSolver> pressure_;
  MPI_Comm comm_;
  PhaseTimers& timers_;
  MomentumRhs next_; // the fused pass's new velocity (the rows either side read the old)
  Field3 div_;
};

} // namespace salto
