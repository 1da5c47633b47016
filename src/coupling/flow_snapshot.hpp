#pragma once
// One time level of the LES as the particles see it: the staggered velocity
// plus the fields derived from it at cell centres (vorticity, convective
// acceleration (u.grad)u), with their ghosts filled. Channel units.
#include <mpi.h>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "particles/flow_sampler.hpp"

namespace salto {

struct FlowSnapshot {
  explicit FlowSnapshot(const ChannelGrid& g);
  // The velocity has two ghost planes in z, so a grain whose predicted
  // position leaves the slab by less than a cell is still interpolated exactly
  // as on one rank.
  static constexpr int kVelocityGhosts = 2;
  Field3 u, v, w;
  Field3 wx, wy, wz; // vorticity at centres (only when needed)
  Field3 cx, cy, cz; // (u . grad) u at centres (only when needed)
  double time = 0.0; // h/u_tau

  // Bytes of one snapshot on this rank with every derived field present (an
  // upper bound: the derived fields are allocated only when needed).
  [[nodiscard]] static double max_bytes(const ChannelGrid& g) {
    constexpr int kFields = 9;
    return kFields * 8.0 * (g.nx + 2.0) * (g.ny + 2.0) * (g.nz_local + 2.0 * kVelocityGhosts);
  }

  // Copies the velocity (ghosts included) and computes what `needs` asks for.
  void capture(const FlowState& s, const ChannelGrid& g, const SampleNeeds& needs, MPI_Comm comm);
  void compute_derived(const ChannelGrid& g, const SampleNeeds& needs, MPI_Comm comm);
};

} // namespace salto
