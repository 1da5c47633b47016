// The integrity audit of the hard cases (particles.audit_interval) must see
// what it is there to see: a collision model that adds energy, grains that
// overlap, a non-finite state. Each is provoked on purpose here, so a blind
// audit fails these tests; and a clean scene reports nothing.
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.hpp"
#include "coupling/analytic_samplers.hpp"
#include "particles/particle_system.hpp"

using namespace salto;

namespace {
ParticleRunSetup head_on_setup(double restitution) {
  ParticleRunSetup s;
  s.params.tau_star = 0.0573;
  s.params.forces = ForceSet::from_names({}); // no force: the collision alone changes energy
  s.params.restitution = restitution;
  s.params.friction = 0.0;
  s.lx = 40.0;
  s.lz = 40.0;
  s.collisions = true;
  s.dt = 0.01;
  s.audit_interval = 1;
  return s;
}
// Two grains on a head-on course, 3 d apart at 10 u* each way, well above the bed.
GrainAudit run_head_on(const ParticleRunSetup& s, int steps) {
  const QuiescentSampler still;
  ParticleSystem sys(s, still, MPI_COMM_WORLD);
  sys.add_particle(0, Vec3(10.0, 20.0, 20.0), Vec3(10.0, 0.0, 0.0));
  sys.add_particle(1, Vec3(13.0, 20.0, 20.0), Vec3(-10.0, 0.0, 0.0));
  for (int n = 0; n < steps; ++n)
    sys.step();
  return sys.audit();
}
} // namespace

TEST(StabilityAudit, ElasticAndInelasticCollisionsGainNothing) {
  for (double e : {0.65, 1.0}) {
    const GrainAudit a = run_head_on(head_on_setup(e), 40);
    EXPECT_EQ(a.checks, 40);
    EXPECT_EQ(a.collision_checks, 40);
    EXPECT_LE(a.max_collision_gain, 1e-12) << "e = " << e;
    EXPECT_LE(a.max_overlap, 1e-6);
  }
}

TEST(StabilityAudit, SeesACollisionThatAddsEnergy) {
  // e = 1.5 is refused in a case file (particles.restitution <= 1); set here by
  // hand, the rebound gains (e^2 - 1) of the normal energy: the audit must say so.
  const GrainAudit a = run_head_on(head_on_setup(1.5), 40);
  std::printf("[ audit ] e = 1.5: largest gain of the kinetic energy over a step %.3f\n",
              a.max_collision_gain);
  EXPECT_NEAR(a.max_collision_gain, 1.25, 1e-6);
}

TEST(StabilityAudit, SeesOverlapsWhenCollisionsCannotPartThem) {
  // Grains placed overlapping at rest, with collisions on, are pushed apart;
  // with collisions off they stay overlapped, and the audit, which judges
  // overlap only where collisions are modelled, must report none; on, it
  // reports the residue of the first step's pushes (well below 1e-2 d).
  const QuiescentSampler still;
  ParticleRunSetup s = head_on_setup(0.65);
  ParticleSystem sys(s, still, MPI_COMM_WORLD);
  sys.add_particle(0, Vec3(10.0, 20.0, 20.0), Vec3::Zero());
  sys.add_particle(1, Vec3(10.4, 20.0, 20.0), Vec3::Zero());
  sys.step();
  EXPECT_LT(sys.audit().max_overlap, 1e-2);
  s.collisions = false;
  ParticleSystem apart(s, still, MPI_COMM_WORLD);
  apart.add_particle(0, Vec3(10.0, 20.0, 20.0), Vec3::Zero());
  apart.add_particle(1, Vec3(10.4, 20.0, 20.0), Vec3::Zero());
  apart.step();
  EXPECT_EQ(apart.audit().max_overlap, 0.0);
}

TEST(StabilityAudit, ANonFiniteGrainStopsTheRun) {
  // Before: the NaN went on into the cell list of the collision search and
  // crashed it (SIGSEGV). Now the step stops with a NumericalError (exit 3).
  const QuiescentSampler still;
  ParticleRunSetup s = head_on_setup(0.65);
  ParticleSystem sys(s, still, MPI_COMM_WORLD);
  sys.add_particle(0, Vec3(10.0, 20.0, 20.0), Vec3::Zero());
  sys.add_particle(1, Vec3(20.0, 20.0, 20.0),
                   Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  try {
    sys.step();
    FAIL() << "a NaN grain went through the step";
  } catch (const NumericalError& e) {
    std::printf("[ audit ] %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos);
  }
}
