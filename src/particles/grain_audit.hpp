#pragma once
// The integrity of the grains at the end of a step, kept as the worst over a
// run (a non-finite grain stops the run at once, ParticleSystem::step): what the hard cases
// (tests/stability/) check, and what a user can ask of any scene (`particles.audit_interval`).
// Lengths in d, speeds in u*.
#include <mpi.h>

#include <cstdint>

namespace salto {

struct ParticleStore;

struct GrainAudit {
  long long checks = 0;            // end-of-step checks made
  double max_depth = 0.0;          // deepest grain centre below the bed's contact level
  double max_overlap = 0.0;        // deepest pair overlap, 1 - centre distance
  double max_speed = 0.0;          // fastest grain
  double max_collision_gain = 0.0; // largest relative gain of the grains' kinetic energy
                                   // (translation + spin) over a step's collisions
  long long collision_checks = 0;  // steps whose collision phase was measured
  double worst_overlap_time = 0.0; // d/u*, when max_overlap was seen

  // The grains' kinetic energy (translation + spin), summed over ranks. Collective.
  static double kinetic_energy(const ParticleStore& store, MPI_Comm comm);
  // A step's collisions took the grains' kinetic energy from `before` to `after`.
  void record_collisions(double before, double after);
  // The end-of-step checks at `time`: the grains' depth below the bed and their
  // speed, and `overlap`, the deepest pair overlap this rank found. Collective.
  void record_step(const ParticleStore& store, double overlap, double time, MPI_Comm comm);
};

// Kinetic energy per unit mass of a solid sphere of diameter 1: translation
// plus spin (I/m = d^2/10), in u*^2.
inline double grain_kinetic_energy(double u2, double spin2) {
  return 0.5 * u2 + 0.05 * spin2;
}

} // namespace salto
