#include "coupling/flow_snapshot.hpp"

#include <algorithm>

#include "core/halo.hpp"

namespace salto {

FlowSnapshot::FlowSnapshot(const ChannelGrid& g)
    : u(g.nx, g.ny, g.nz_local, kVelocityGhosts), v(g.nx, g.ny, g.nz_local, kVelocityGhosts),
      w(g.nx, g.ny, g.nz_local, kVelocityGhosts) {}

namespace {
// The slab's planes (x and y ghosts included) into the wider field, whose z
// ghosts then come from the neighbours.
void widen(const Field3& from, Field3& wide, MPI_Comm comm) {
  const auto plane = static_cast<std::size_t>(from.stride_z());
  for (int k = 0; k < from.nz_local(); ++k)
    std::copy(from.plane(k), from.plane(k) + plane, wide.plane(k));
  exchange_z_planes(wide, comm);
}
} // namespace

void FlowSnapshot::capture(const FlowState& s, MPI_Comm comm) {
  widen(s.u, u, comm);
  widen(s.v, v, comm);
  widen(s.w, w, comm);
  time = s.time;
}

} // namespace salto
