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
class RoughnessForcing;

// The explicit terms N of one row (j, k): u and w at the cell centres' height
// y_c(j), v at the face y_f(j) (0 on the bottom wall, j = 0).
void explicit_terms_row(const ChannelGrid& g, const FlowState& s, double nu,
                        bool include_y_diffusion, int j, int k, MomentumRhs& out);

// The separate passes (the fd2 step itself runs fused_explicit_substep below;
// these stay as its reference and for the x-z path's tests):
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

// What N holds: molecular diffusion (nu, its wall-normal part when y is
// explicit), the SGS stress divergence and the roughness drag when given.
struct ExplicitTerms {
  double nu;
  bool include_y_diffusion;
  const EddyViscosity* sgs = nullptr;
  const RoughnessForcing* roughness = nullptr;
};
// The fd2 substep's explicit part in one pass over memory: per row N (as
// convection_and_diffusion, then the SGS divergence and the roughness drag) and
// the update of rk_explicit_update, the new velocity written to `next` since
// the rows either side still read the old one. `n` holds N_prev on entry and N
// on return (each node's N_prev is read only there). Gives the same bits as
// convection_and_diffusion + RoughnessForcing::add + rk_explicit_update.
// `next`'s ghosts and walls are the caller's (the boundary conditions).
void fused_explicit_substep(const ChannelGrid& g, const FlowState& s, const ExplicitTerms& terms,
                            const RkUpdate& c, MomentumRhs& n, MomentumRhs& next);

} // namespace salto
