// End-of-step integrity checks of the grains (grain_audit.hpp): each check is
// collective and reduced at once, so every rank holds the run's worst values.
#include "particles/grain_audit.hpp"

#include <algorithm>
#include <cmath>

#include "core/mpi_comm.hpp"
#include "particles/cell_list.hpp"
#include "particles/particle_system.hpp"

namespace salto {

double ParticleSystem::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t p = 0; p < store_.size(); ++p)
    e += grain_kinetic_energy(store_.velocity(p).squaredNorm(), store_.spin(p).squaredNorm());
  return Comm(comm_).sum(e);
}

void ParticleSystem::audit_collision_energy(double energy_before) {
  const double after = kinetic_energy();
  // Collisions dissipate (e <= 1, friction); the overlap pushes and the
  // impulses of the pairs a grain shares in one step must not add energy.
  const double gain = energy_before > 0.0 ? (after - energy_before) / energy_before : 0.0;
  audit_.max_collision_gain = std::max(audit_.max_collision_gain, gain);
  ++audit_.collision_checks;
}

void ParticleSystem::audit_step() {
  const Comm comm(comm_);
  const std::size_t n = store_.size();
  double depth = 0.0, speed = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    depth = std::max(depth, kContactLevel - store_.y[p]);
    speed = std::max(speed, store_.velocity(p).norm());
  }
  double overlap = 0.0;
  if (setup_.collisions) {
    // Without grain collisions grains pass through each other by design.
    const std::vector<Vec3> pos = start_positions(grains_with_copies(1.0));
    const PeriodicBox box{setup_.lx, setup_.lz};
    for (const auto& [i, j] : neighbour_pairs(pos, box, 1.0))
      overlap = std::max(overlap, 1.0 - box.minimum_image(pos[j] - pos[i]).norm());
  }
  ++audit_.checks;
  audit_.max_depth = std::max(audit_.max_depth, comm.max(depth));
  audit_.max_speed = std::max(audit_.max_speed, comm.max(speed));
  overlap = comm.max(overlap);
  if (overlap > audit_.max_overlap) {
    audit_.max_overlap = overlap;
    audit_.worst_overlap_time = time_;
  }
}

} // namespace salto
