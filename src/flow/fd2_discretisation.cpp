#include "flow/fd2_discretisation.hpp"

#include <utility>

#include "core/halo.hpp"
#include "flow/projection.hpp"

namespace salto {

Fd2Discretisation::Fd2Discretisation(const ChannelGrid& g, std::unique_ptr<PressureSolver> pressure,
                                     MPI_Comm comm, PhaseTimers& timers)
    : g_(g), pressure_(std::move(pressure)), comm_(comm), timers_(timers), next_(g),
      div_(g.nx, g.ny, g.nz_local) {}

double Fd2Discretisation::max_divergence(const FlowState& s) const {
  return max_abs_divergence(g_, s, comm_);
}

void Fd2Discretisation::explicit_substep(FlowState& s, const ExplicitTerms& terms,
                                         const RkUpdate& c, const XzStrain* /*strain*/,
                                         MomentumRhs& n_prev) {
  // The explicit terms and the update in one pass; the new velocity (in
  // next_) becomes the state's, its walls and ghosts set by the caller.
  ScopedTimer t(timers_.slot("momentum_terms"));
  fused_explicit_substep(g_, s, terms, c, n_prev, next_);
  std::swap(s.u, next_.u);
  std::swap(s.v, next_.v);
  std::swap(s.w, next_.w);
}

void Fd2Discretisation::project(double dt_k, int slot, FlowState& s, Field3& step_p) {
  {
    ScopedTimer t(timers_.slot("pressure_rhs"));
    divergence(g_, s, 1.0 / dt_k, div_);
  }
  {
    ScopedTimer t(timers_.slot("pressure_solve"));
    pressure_->set_projection_slot(slot);
    pressure_->solve(div_, step_p);
  }
  ScopedTimer t(timers_.slot("projection"));
  exchange_halo(step_p, comm_);
  subtract_gradient(g_, step_p, dt_k, s);
  // s.p: this solve's phi; step_p: what s.p held (the step's pressure).
  std::swap(s.p, step_p);
}

} // namespace salto
