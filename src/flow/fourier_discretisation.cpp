#include "flow/fourier_discretisation.hpp"

#include <utility>

#include "flow/roughness_forcing.hpp"

namespace salto {

FourierDiscretisation::FourierDiscretisation(const ChannelGrid& g, XzScheme scheme, bool sgs,
                                             MPI_Comm comm, PhaseTimers& timers)
    : g_(g), timers_(timers), pressure_(std::make_unique<FftPoissonSolver>(g, comm, scheme)),
      terms_(g, scheme, *pressure_, comm), n_(g) {
  if (sgs) strain_.emplace(g);
}

double FourierDiscretisation::diffusion_factor() const {
  const double fd2 = 4.0 * (1.0 / (g_.dx * g_.dx) + 1.0 / (g_.dz * g_.dz));
  return terms_.max_second() / fd2;
}

double FourierDiscretisation::max_divergence(const FlowState& s) const {
  return terms_.max_divergence(s);
}

const XzStrain* FourierDiscretisation::prepare_substep(int k, const FlowState& s, bool sgs) {
  ScopedTimer t(timers_.slot("xz_transforms"));
  // Substeps 1 and 2 start from the last projection's spectra; each step
  // starts from the state alone, so a restart repeats it exactly.
  if (k == 0) terms_.transform_velocity(s);
  if (!sgs || !strain_) return nullptr;
  terms_.strain_derivatives(*strain_);
  return &*strain_;
}

void FourierDiscretisation::explicit_substep(FlowState& s, const ExplicitTerms& terms,
                                             const RkUpdate& c, const XzStrain* strain,
                                             MomentumRhs& n_prev) {
  {
    // Convection, molecular diffusion and the SGS stress divergence in one pass.
    ScopedTimer t(timers_.slot("momentum_terms"));
    terms_.convection_and_diffusion(s, terms.nu, terms.include_y_diffusion, terms.sgs, strain, n_);
  }
  if (terms.roughness) {
    ScopedTimer t(timers_.slot("roughness"));
    terms.roughness->add(s, n_);
  }
  ScopedTimer t(timers_.slot("rk_update"));
  rk_explicit_update(g_, c, n_, n_prev, s);
  std::swap(n_, n_prev);
}

void FourierDiscretisation::project(double dt_k, int slot, FlowState& s, Field3& step_p) {
  ScopedTimer t(timers_.slot("pressure_solve"));
  // Only the last substep's pressure is the step's; after the step step_p
  // keeps it, as the fd2 path's swap does.
  if (slot == 3) std::swap(s.p, step_p);
  terms_.project(dt_k, s, slot >= 2);
}

} // namespace salto
