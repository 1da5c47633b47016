#pragma once
// One stored time level of the LES velocity (a replay's snapshot), staggered,
// with its ghosts filled. Channel units. What the grains read is FlowLevels.
#include <mpi.h>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "flow/flow_state.hpp"

namespace salto {

struct FlowSnapshot {
  explicit FlowSnapshot(const ChannelGrid& g);
  // The velocity has two ghost planes in z, so a grain whose predicted
  // position leaves the slab by less than a cell is still interpolated exactly
  // as on one rank.
  static constexpr int kVelocityGhosts = 2;
  Field3 u, v, w;
  double time = 0.0; // h/u_tau

  // Bytes of one snapshot on this rank.
  [[nodiscard]] static double bytes(const ChannelGrid& g) {
    return 3 * 8.0 * (g.nx + 2.0) * (g.ny + 2.0) * (g.nz_local + 2.0 * kVelocityGhosts);
  }
  // Copies the velocity, ghosts included.
  void capture(const FlowState& s, MPI_Comm comm);
};

} // namespace salto
