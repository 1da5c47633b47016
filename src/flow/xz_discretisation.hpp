#pragma once
// How x and z are differenced, behind one interface: everything a step of
// the channel LES does that depends on the x-z scheme (the explicit terms and
// their RK update, the projection, the divergence, the explicit diffusion
// bound, the strain rates the SGS model reads, the flow-rate hold's shift).
// The stepper (ChannelFlow) holds one and never knows which scheme it is:
//   fd2_discretisation.hpp      second-order staggered stencils, one fused pass
//   fourier_discretisation.hpp  Fourier-diagonal schemes (spectral, compact6)
#include <mpi.h>

#include <memory>
#include <string>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "core/phase_timers.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/pressure_solver.hpp"
#include "flow/xz_scheme.hpp"

namespace salto {

struct XzStrain;

class XzDiscretisation {
public:
  virtual ~XzDiscretisation() = default;

  // The scheme's largest k'^2 along x and z over fd2's 4/dx^2 + 4/dz^2: the
  // explicit diffusion bound of the stable step scales with it (fd2: 1).
  [[nodiscard]] virtual double diffusion_factor() const = 0;
  // max |D u| over the grid, D this scheme's divergence (collective).
  [[nodiscard]] virtual double max_divergence(const FlowState& s) const = 0;
  // Before the SGS model reads the strain in substep k: what the scheme
  // computes of the velocity first. Returns the x-z strain derivatives the
  // model reads, or nullptr when it differences the state itself (fd2).
  virtual const XzStrain* prepare_substep(int k, const FlowState& s, bool sgs) = 0;
  // The explicit terms N and the RK update: s.u, v, w become the substep's
  // predictor; `n_prev` holds N_prev on entry and this substep's N on return.
  // Ghosts and walls are the caller's.
  virtual void explicit_substep(FlowState& s, const ExplicitTerms& terms, const RkUpdate& c,
                                const XzStrain* strain, MomentumRhs& n_prev) = 0;
  // u -= dt_k G phi with D G phi = D u / dt_k; s.p becomes phi. `slot`: the RK
  // substep 0-2, or 3 for the projection after the step, which keeps the
  // step's pressure in `step_p` (its increment in s.p).
  virtual void project(double dt_k, int slot, FlowState& s, Field3& step_p) = 0;
  // u += shift where the scheme keeps a copy of it (the flow-rate hold).
  virtual void shift_mean_u(double shift) = 0;
  [[nodiscard]] virtual const PressureSolver& pressure_solver() const = 0;
};

// The scheme's choices of a flow: the scheme, its pressure solver, whether
// an SGS model reads the strain.
struct XzChoice {
  XzScheme scheme = XzScheme::Fd2;
  std::string pressure_solver = "fft";
  std::string petsc_options;
  bool sgs = true;
};

// The discretisation `choice` names; `timers` (the flow's) time its phases.
std::unique_ptr<XzDiscretisation> make_xz_discretisation(const ChannelGrid& g,
                                                         const XzChoice& choice, MPI_Comm comm,
                                                         PhaseTimers& timers);

} // namespace salto
