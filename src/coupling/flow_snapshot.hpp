#pragma once
// One time level of the LES as the particles see it: the staggered velocity
// plus the fields derived from it at cell centres (vorticity, convective
// acceleration (u.grad)u), with their ghosts filled. Channel units. Stored as
// records per node (u, v, w together; the six derived values together): a
// grain reads all of them at the same few nodes, so one cache line serves
// several fields (BM_GrainsInLes: see docs/performance.md).
#include <mpi.h>

#include "core/grid.hpp"
#include "core/node_records.hpp"
#include "flow/flow_state.hpp"
#include "particles/flow_sampler.hpp"

namespace salto {

struct FlowSnapshot {
  explicit FlowSnapshot(const ChannelGrid& g);
  // The velocity has two ghost planes in z, so a grain whose predicted
  // position leaves the slab by less than a cell is still interpolated exactly
  // as on one rank.
  static constexpr int kVelocityGhosts = 2;
  // Node (i, j, k): u on its x face, v on its y face, w on its z face (the
  // staggered fields' own indices).
  NodeRecords<3> velocity;
  // Centre of cell (i, j, k): vorticity (wx, wy, wz) then (u . grad) u
  // (cx, cy, cz); allocated only when needed.
  NodeRecords<6> derived;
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
