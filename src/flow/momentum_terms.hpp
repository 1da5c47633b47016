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

// out = -div(u u) + nu (d2/dx2 + d2/dz2 [+ d2/dy2 if include_y_diffusion]).
void convection_and_diffusion(const ChannelGrid& g, const FlowState& s, double nu,
                              bool include_y_diffusion, MomentumRhs& out);

// out += nu d2/dy2 applied to u, v, w (scaled by `factor`).
void add_wall_normal_diffusion(const ChannelGrid& g, const FlowState& s, double nu_factor,
                               MomentumRhs& out);

} // namespace salto
