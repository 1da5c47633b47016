#pragma once
// Explicit momentum terms of the RK3 step: energy-conserving divergence-form
// convection (mass fluxes interpolated with the cell-width weights, advected
// velocity with plain averages) and molecular diffusion nu * Laplacian, with
// the wall-normal part left out when it is treated implicitly.
#include "core/grid.hpp"
#include "flow/flow_state.hpp"

namespace salto {

struct MomentumRhs {
  explicit MomentumRhs(const ChannelGrid& g)
      : u(g.nx, g.ny, g.nz_local), v(g.nx, g.ny, g.nz_local), w(g.nx, g.ny, g.nz_local) {}
  Field3 u, v, w;
};

class EddyViscosity;

// out = -div(u u) + nu (d2/dx2 + d2/dz2 [+ d2/dy2 if include_y_diffusion])
//       [+ div(2 nu_t S) when an updated SGS model is given].
void convection_and_diffusion(const ChannelGrid& g, const FlowState& s, double nu,
                              bool include_y_diffusion, MomentumRhs& out,
                              const EddyViscosity* sgs = nullptr);

// The explicit part of one RK3 substep, in place:
//   q += dt [gamma N(q) + zeta N_prev + a d2q/dy2 + drive e_x],
// with a = alpha_k nu the Crank-Nicolson explicit half (0 when y is explicit).
struct RkUpdate {
  double dt, gamma, zeta;
  double explicit_y_diffusion; // alpha_k nu
  double drive;                // -dP/dx times the substep fraction
};
void rk_explicit_update(const ChannelGrid& g, const RkUpdate& c, const MomentumRhs& n_now,
                        const MomentumRhs& n_old, FlowState& s);

} // namespace salto
