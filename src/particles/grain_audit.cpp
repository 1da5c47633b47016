// End-of-step integrity checks of the grains (grain_audit.hpp): each check is
// collective and reduced at once, so every rank holds the run's worst values.
#include "particles/grain_audit.hpp"

#include <algorithm>
#include <cmath>

#include "core/mpi_comm.hpp"
#include "particles/grain_flight.hpp"
#include "particles/particle_store.hpp"

namespace salto {

double GrainAudit::kinetic_energy(const ParticleStore& store, MPI_Comm comm) {
  double e = 0.0;
  for (std::size_t p = 0; p < store.size(); ++p)
    e += grain_kinetic_energy(store.velocity(p).squaredNorm(), store.spin(p).squaredNorm());
  return Comm(comm).sum(e);
}

void GrainAudit::record_collisions(double before, double after) {
  // Collisions dissipate (e <= 1, friction); the overlap pushes and the
  // impulses of the pairs a grain shares in one step must not add energy.
  const double gain = before > 0.0 ? (after - before) / before : 0.0;
  max_collision_gain = std::max(max_collision_gain, gain);
  ++collision_checks;
}

void GrainAudit::record_step(const ParticleStore& store, double overlap, double time,
                             MPI_Comm comm) {
  const Comm c(comm);
  double depth = 0.0, speed = 0.0;
  for (std::size_t p = 0; p < store.size(); ++p) {
    depth = std::max(depth, kContactLevel - store.y[p]);
    speed = std::max(speed, store.velocity(p).norm());
  }
  ++checks;
  max_depth = std::max(max_depth, c.max(depth));
  max_speed = std::max(max_speed, c.max(speed));
  overlap = c.max(overlap);
  if (overlap > max_overlap) {
    max_overlap = overlap;
    worst_overlap_time = time;
  }
}

} // namespace salto
