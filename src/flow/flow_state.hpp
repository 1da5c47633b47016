#pragma once
// The flow's unknowns on the staggered grid (channel units: h = 1, u_tau = 1
// nominal): u at x-faces, v at y-faces (v = 0 on the walls j = 0, ny), w at
// z-faces, p at cell centres.
#include <mpi.h>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

enum class WallCondition { NoSlip, FreeSlip };

struct FlowState {
  explicit FlowState(const ChannelGrid& g)
      : u(g.nx, g.ny, g.nz_local), v(g.nx, g.ny, g.nz_local), w(g.nx, g.ny, g.nz_local),
        p(g.nx, g.ny, g.nz_local) {}
  Field3 u, v, w, p;
  double time = 0.0; // h/u_tau
  long long step = 0;
  double dpdx_drive = 1.0; // -dP/dx of the mean driving, u_tau^2/h
};

// Sets the wall ghost values (u, w) and the wall-face v, then fills x and z ghosts.
void apply_boundary_conditions(FlowState& s, WallCondition bottom, WallCondition top,
                               MPI_Comm comm);

} // namespace salto
