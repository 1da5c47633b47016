// Bed and grain collisions: conservation laws, hand-worked rebounds, the
// cell list against brute force, no persistent overlap, jump detection.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>

#include "core/mpi_comm.hpp"
#include "coupling/analytic_samplers.hpp"
#include "particles/cell_list.hpp"
#include "particles/hard_sphere_collision.hpp"
#include "particles/layer_statistics.hpp"
#include "particles/particle_system.hpp"
#include "particles/rough_bed.hpp"

using namespace salto;

namespace {
Vec3 random_vec(std::mt19937_64& g, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  return {d(g), d(g), d(g)};
}
// Kinetic energy of a solid sphere of unit mass and radius 1/2: I = m d^2 / 10.
double energy(const SphereState& s) {
  return 0.5 * s.velocity.squaredNorm() + 0.5 * 0.1 * s.spin.squaredNorm();
}
// Grains under their weight alone over a flat bed that returns every impact
// elastically and without friction (pocket angle 0), no spin.
ParticleRunSetup elastic_flat_bed(double dt) {
  ParticleRunSetup s;
  s.params.tau_star = 0.05;
  s.params.forces = ForceSet::from_names({"weight"});
  s.params.restitution = 1.0;
  s.params.friction = 0.0;
  s.params.pocket_angle = 0.0;
  s.params.spin = false;
  s.dt = dt;
  return s;
}
} // namespace

TEST(BedCollision, ElasticFrictionlessFlatBedConservesEnergy) {
  std::mt19937_64 g(1);
  for (int n = 0; n < 1000; ++n) {
    SphereState p{random_vec(g, 5.0), random_vec(g, 5.0)};
    p.velocity.y() = -std::abs(p.velocity.y()) - 0.1;
    const Vec3 before = p.velocity;
    wall_rebound(p, Vec3(0, -1, 0), 1.0, 0.0);
    EXPECT_NEAR(p.velocity.squaredNorm(), before.squaredNorm(), 1e-12);
    EXPECT_NEAR(p.velocity.y(), -before.y(), 1e-14);
    EXPECT_NEAR(p.velocity.x(), before.x(), 1e-14);
  }
}

TEST(BedCollision, SlidingBranchByHand) {
  // u = 2, v = -1, no spin, e = 0.5, f = 0.1: slip 2 > (7/2) f (1+e) |v| = 0.525, so
  // sliding: u' = u + f (1+e) v = 2 - 0.15, v' = 0.5, omega_z' = (5/(2r)) f (1+e) v (-1)...
  SphereState p{Vec3(2.0, -1.0, 0.0), Vec3::Zero()};
  const auto out = wall_rebound(p, Vec3(0, -1, 0), 0.5, 0.1);
  EXPECT_TRUE(out.sliding);
  EXPECT_NEAR(p.velocity.x(), 2.0 - 0.15, 1e-14);
  EXPECT_NEAR(p.velocity.y(), 0.5, 1e-14);
  // omega_z' = omega_z + (5/(2r)) eps_x f (1+e) v with eps_x = 1, r = 1/2: -0.75.
  EXPECT_NEAR(p.spin.z(), -0.75, 1e-14);
  EXPECT_NEAR(p.spin.x(), 0.0, 1e-14);
}

TEST(BedCollision, StickingBranchByHand) {
  // u = 0.1, v = -2: slip 0.1 < 0.525 f..., so non-sliding:
  // u' = (5/7)(u - (2/5) r omega_z) = 5/70, v' = -e v = 1, omega_z' = -u'/r (rolling).
  SphereState p{Vec3(0.1, -2.0, 0.0), Vec3::Zero()};
  const auto out = wall_rebound(p, Vec3(0, -1, 0), 0.5, 0.1);
  EXPECT_FALSE(out.sliding);
  EXPECT_NEAR(p.velocity.x(), 5.0 / 70.0, 1e-14);
  EXPECT_NEAR(p.velocity.y(), 1.0, 1e-14);
  EXPECT_NEAR(p.spin.z(), -p.velocity.x() / 0.5, 1e-14);
  // The contact point no longer slips.
  const Vec3 contact_slip = p.velocity + 0.5 * p.spin.cross(Vec3(0, -1, 0));
  EXPECT_NEAR(contact_slip.x(), 0.0, 1e-14);
}

TEST(BedCollision, RoughBedNeverSendsGrainsIntoTheBed) {
  const CounterRng rng(7);
  std::mt19937_64 g(3);
  int double_collisions = 0;
  for (int n = 0; n < 20000; ++n) {
    SphereState p{Vec3(std::uniform_real_distribution<double>(0.5, 12)(g),
                       -std::uniform_real_distribution<double>(0.05, 3)(g), 0.3),
                  random_vec(g, 3.0)};
    const double e0 = energy(p);
    const BedImpact hit =
        rough_bed_rebound(p, ImpactRestitution{0.65}, 0.1, M_PI / 6, rng, n, 1, 0);
    if (hit.rebounds > 1) ++double_collisions;
    EXPECT_GE(hit.normal.y(), std::cos(M_PI / 6) - 1e-12);
    EXPECT_GT(p.velocity.y(), 0.0) << "impact " << n;
    EXPECT_LE(energy(p), e0 * (1 + 1e-12));
  }
  std::printf("[ rough bed ] %d double collisions in 20000 impacts\n", double_collisions);
}

// The random-tilt bed: every rebound leaves the bed, loses energy, and meets
// a plane tilted within the largest tilt about the spanwise axis; with no
// tilt it is the flat wall's rebound.
TEST(BedCollision, TiltedPlaneBedNeverSendsGrainsIntoTheBed) {
  const CounterRng rng(7);
  std::mt19937_64 g(3);
  const double tilt = M_PI / 6;
  for (int n = 0; n < 20000; ++n) {
    SphereState p{Vec3(std::uniform_real_distribution<double>(0.5, 12)(g),
                       -std::uniform_real_distribution<double>(0.05, 3)(g), 0.3),
                  random_vec(g, 3.0)};
    SphereState flat = p;
    const double e0 = energy(p);
    const BedImpact hit = tilted_plane_rebound(p, ImpactRestitution{0.65}, 0.1, tilt, rng, n, 1, 0);
    EXPECT_GE(hit.normal.y(), std::cos(tilt) - 1e-12);
    EXPECT_EQ(hit.normal.z(), 0.0);
    EXPECT_GT(p.velocity.y(), 0.0) << "impact " << n;
    EXPECT_LE(energy(p), e0 * (1 + 1e-12));
    SphereState level = flat;
    tilted_plane_rebound(level, ImpactRestitution{0.65}, 0.1, 0.0, rng, n, 1, 0);
    wall_rebound(flat, Vec3(0, -1, 0), 0.65, 0.1);
    EXPECT_EQ(level.velocity, flat.velocity);
    EXPECT_EQ(level.spin, flat.spin);
  }
}

TEST(ParticleCollision, ConservationLaws) {
  std::mt19937_64 g(11);
  for (int n = 0; n < 10000; ++n) {
    SphereState a{random_vec(g, 3), random_vec(g, 5)}, b{random_vec(g, 3), random_vec(g, 5)};
    const Vec3 nrm = random_vec(g, 1).normalized();
    if (nrm.dot(a.velocity - b.velocity) <= 0) continue; // only approaching pairs collide
    const double e = std::uniform_real_distribution<double>(0, 1)(g);
    const double f = std::uniform_real_distribution<double>(0, 0.8)(g);
    const Vec3 p0 = a.velocity + b.velocity;
    const double g0 = nrm.dot(a.velocity - b.velocity);
    // Angular momentum about the contact point c = x1 + n/2 (x1 = 0, x2 = n):
    // L = sum m (x - c) x u + I omega.
    auto angular = [&](const SphereState& s1, const SphereState& s2) {
      return Vec3((-0.5 * nrm).cross(s1.velocity) + (0.5 * nrm).cross(s2.velocity) +
                  0.1 * (s1.spin + s2.spin));
    };
    const Vec3 l0 = angular(a, b);
    const double e0 = energy(a) + energy(b);
    binary_collision(a, b, nrm, e, f);
    EXPECT_LT((a.velocity + b.velocity - p0).norm(), 1e-13);
    EXPECT_LT((angular(a, b) - l0).norm(), 1e-13);
    EXPECT_NEAR(nrm.dot(a.velocity - b.velocity), -e * g0, 1e-13);
    EXPECT_LE(energy(a) + energy(b), e0 * (1 + 1e-13));
  }
}

TEST(CellList, FindsExactlyTheBruteForcePairs) {
  std::mt19937_64 g(5);
  for (int trial = 0; trial < 30; ++trial) {
    // The last trials: boxes of exactly 3 to 4 cells across, where the
    // periodic neighbours of a cell on both sides are one cell apart.
    const PeriodicBox box =
        trial < 20 ? PeriodicBox{40.0, 25.0} : PeriodicBox{3.4 + 0.1 * (trial - 20), 3.6};
    std::vector<Vec3> pos(trial < 20 ? 800 : 60);
    for (auto& p : pos)
      p = Vec3(std::uniform_real_distribution<double>(-box.lx, 2 * box.lx)(g), // unwrapped
               std::uniform_real_distribution<double>(0.5, 6)(g),
               std::uniform_real_distribution<double>(-box.lz, 2 * box.lz)(g));
    const double cutoff = trial < 20 ? 1.0 + 0.3 * trial / 20.0 : 1.1;
    // The pairs come in no particular order.
    auto sorted_pairs = [](std::vector<std::pair<int, int>> v) {
      std::sort(v.begin(), v.end());
      return v;
    };
    const auto slow = sorted_pairs(neighbour_pairs_brute_force(pos, box, cutoff));
    EXPECT_EQ(sorted_pairs(neighbour_pairs(pos, box, cutoff)), slow) << "trial " << trial;
    EXPECT_GT(slow.size(), 10u);
    // Only the pairs with an active particle: every one active (the full
    // search), a quarter, and one in fifty (coarser cells for a few).
    for (const int one_in : {1, 4, 50}) {
      std::vector<char> active(pos.size());
      for (auto& a : active)
        a = std::uniform_int_distribution<int>(0, one_in - 1)(g) == 0;
      auto some = slow;
      std::erase_if(some, [&](const auto& q) { return !active[q.first] && !active[q.second]; });
      EXPECT_EQ(sorted_pairs(neighbour_pairs(pos, box, cutoff, &active)), some)
          << "trial " << trial << ", one in " << one_in << " active";
    }
  }
}

// A table kept across the sweeps of overlap removal: its pairs are the brute
// force's within its reach, and the grains it finds near a point (inside the
// box or not, above and below the grains) are exactly those within reach.
TEST(CellList, TableFindsThePairsAndTheGrainsNearAPoint) {
  std::mt19937_64 g(7);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(g);
  };
  // Grains over the whole box (periodic images too), on an arc of z (a
  // rank's slab: inside the box, and across its seam), and sparse (cells
  // merged in x and z): pairs and grains near a point against every pair.
  struct Scene {
    PeriodicBox box;
    int count;
    double z_lo, z_hi; // the grains' z (whole box: -lz .. 2 lz)
  };
  const Scene scenes[] = {{{40.0, 25.0}, 800, -25.0, 50.0},  {{3.5, 3.6}, 40, -3.6, 7.2},
                          {{40.0, 25.0}, 600, 10.0, 18.0},   {{40.0, 25.0}, 600, 21.0, 29.0},
                          {{40.0, 25.0}, 600, -29.0, -21.0}, {{200.0, 100.0}, 1500, 0.0, 100.0},
                          {{200.0, 100.0}, 300, 40.0, 70.0}, {{200.0, 100.0}, 1200, 2.0, 96.0}};
  for (const Scene& sc : scenes) {
    const PeriodicBox box = sc.box;
    std::vector<Vec3> pos(static_cast<std::size_t>(sc.count));
    for (auto& p : pos)
      p = Vec3(uniform(-box.lx, 2 * box.lx), uniform(0.5, 6), uniform(sc.z_lo, sc.z_hi));
    const double reach = 1.5;
    const CellTable table(pos, box, reach);
    auto pairs = table.pairs();
    std::sort(pairs.begin(), pairs.end());
    const auto slow_pairs = neighbour_pairs_brute_force(pos, box, reach);
    EXPECT_EQ(pairs, slow_pairs) << "box " << box.lx << ", z " << sc.z_lo << ".." << sc.z_hi;
    EXPECT_GT(slow_pairs.size(), 10u);
    int found = 0;
    for (int trial = 0; trial < 600; ++trial) {
      // Half the points around the grains' z (the gap's edges), half anywhere.
      const double z = trial % 2 ? uniform(sc.z_lo - 3, sc.z_hi + 3) : uniform(-box.lz, 2 * box.lz);
      const Vec3 x(uniform(-box.lx, 2 * box.lx), uniform(-2, 9), z);
      std::vector<int> near, slow;
      table.near(x, near);
      std::sort(near.begin(), near.end());
      for (int j = 0; j < static_cast<int>(pos.size()); ++j)
        if (box.minimum_image(pos[static_cast<std::size_t>(j)] - x).squaredNorm() < reach * reach)
          slow.push_back(j);
      EXPECT_EQ(near, slow) << "box " << box.lx << ", z " << sc.z_lo << ", trial " << trial;
      found += static_cast<int>(slow.size());
    }
    EXPECT_GT(found, 10);
  }
}

// Grains far above the rest share the search's top row of cells: the same
// pairs, with a table of cells bounded by the grain count (a grain 1e12 d
// up once asked for rows to reach it).
TEST(CellList, GrainsFarAboveTheRestFindTheSamePairs) {
  std::mt19937_64 g(11);
  const PeriodicBox box{40.0, 25.0};
  std::vector<Vec3> pos;
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(g);
  };
  for (int i = 0; i < 600; ++i)
    pos.emplace_back(uniform(0, box.lx), uniform(0.5, 6), uniform(0, box.lz));
  for (int i = 0; i < 200; ++i) // a cluster 1e4 d up, 3 d deep
    pos.emplace_back(uniform(0, 8), uniform(1e4, 1e4 + 3), uniform(0, 5));
  pos.emplace_back(3.0, 1e12, 2.0);
  auto sorted_pairs = [](std::vector<std::pair<int, int>> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  const auto slow = sorted_pairs(neighbour_pairs_brute_force(pos, box, 1.2));
  EXPECT_EQ(sorted_pairs(neighbour_pairs(pos, box, 1.2)), slow);
  EXPECT_GT(std::count_if(slow.begin(), slow.end(), [](const auto& q) { return q.first >= 600; }),
            50);
}

TEST(ParticleCollision, NoPersistentOverlapInADenseBox) {
  const LogLawSampler flow(17.5, 0.25);
  ParticleRunSetup s;
  s.params.tau_star = 0.0573;
  s.params.forces = ForceSet::from_names({"weight", "drag", "lift"});
  s.lx = 20.0;
  s.lz = 10.0;
  s.collisions = true;
  s.dt = 0.01;
  ParticleSystem sys(s, flow, MPI_COMM_WORLD);
  sys.seed_particles(300, 4.0); // about 0.6 grains per d^2 of bed
  const PeriodicBox box{s.lx, s.lz};
  int persistent = 0, worst_steps = 0;
  std::map<std::pair<std::uint64_t, std::uint64_t>, int> overlapping;
  for (int n = 0; n < 400; ++n) {
    sys.step();
    std::vector<std::uint64_t> ids;
    std::vector<double> x, z;
    sys.gather_positions(ids, x, z);
    // Heights are not gathered; overlap is judged in 3-D on rank 0 from its own copy.
    if (Comm().size() > 1) continue;
    const auto& st = sys.store();
    std::vector<Vec3> pos(st.size());
    for (std::size_t p = 0; p < st.size(); ++p)
      pos[p] = st.position(p);
    std::map<std::pair<std::uint64_t, std::uint64_t>, int> now;
    // Overlap deeper than 1e-5 d: the push-apart sweeps settle dense clusters to
    // about 1e-6 d, below which contact is taken as touching.
    for (const auto& [i, j] : neighbour_pairs(pos, box, 1.0 - 1e-5)) {
      const auto key = std::minmax(st.id[i], st.id[j]);
      now[key] = overlapping.count(key) ? overlapping[key] + 1 : 1;
      worst_steps = std::max(worst_steps, now[key]);
      if (now[key] > 2) ++persistent;
    }
    overlapping = now;
    for (std::size_t p = 0; p < st.size(); ++p)
      ASSERT_GE(st.y[p], 0.5 - 1e-12);
  }
  const auto c = sys.counters();
  if (Comm().is_root())
    std::printf("[ dense box ] %lld grain collisions, %lld bed impacts; longest overlap %d steps\n",
                c.particle_collisions, c.bed_impacts, worst_steps);
  EXPECT_GT(c.particle_collisions, 100);
  EXPECT_EQ(persistent, 0);
}

TEST(Jumps, DetectedOnAnAnalyticTrajectory) {
  // Weight only, e = 1, f = 0, flat bed (pocket angle 0): identical parabolic hops
  // with H = v0^2 / (2 g), T = 2 v0 / g, L = u0 T, g = 1 / (tau* s).
  const QuiescentSampler still;
  const ParticleRunSetup s = elastic_flat_bed(0.001);
  ParticleSystem sys(s, still, MPI_COMM_WORLD);
  const double u0 = 3.0, v0 = 2.0, grav = 1.0 / (s.params.tau_star * s.params.s());
  sys.add_particle(0, Vec3(0.0, 0.5, 0.5), Vec3(u0, v0, 0.0));
  for (int n = 0; n < 20000; ++n)
    sys.step();
  const auto jumps = sys.gather_jumps();
  if (!Comm().is_root()) return;
  ASSERT_GT(jumps.size(), 10u);
  const double T = 2 * v0 / grav, H = v0 * v0 / (2 * grav), L = u0 * T;
  for (const Jump& j : jumps) {
    EXPECT_NEAR(j.duration, T, 1e-9);
    EXPECT_NEAR(j.height, H, 2e-6); // the apex falls between steps
    EXPECT_NEAR(j.length, L, 1e-8);
    EXPECT_NEAR(j.mean_u, u0, 1e-9);
  }
  std::printf("[ jumps ] %zu hops: H = %.6f (exact %.6f), L = %.6f (%.6f), T = %.6f (%.6f)\n",
              jumps.size(), jumps[3].height, H, jumps[3].length, L, jumps[3].duration, T);
}

TEST(Jumps, SubStepHopDrivenBackIntoTheBedIsNotAJump) {
  // Grain 0 falls onto a flat elastic bed and rebounds mid-step; grain 1 comes
  // down on it, and on the step's chords the two meet before that rebound, so
  // the collision sends grain 0 back into the bed at the step's end. The hop
  // between its rebound and the step's end is not resolved by the step: one
  // bed contact, counted as a sub-step hop, not a jump.
  const QuiescentSampler still;
  ParticleRunSetup s = elastic_flat_bed(0.1);
  s.collisions = true;
  ParticleSystem sys(s, still, MPI_COMM_WORLD);
  sys.add_particle(0, Vec3(1.0, 0.6, 0.5), Vec3(0.0, -2.0, 0.0));
  sys.add_particle(1, Vec3(1.0, 1.7, 0.5), Vec3(3.0, -5.0, 0.0));
  sys.step();
  const auto c = sys.counters();
  EXPECT_EQ(c.bed_impacts, 2); // the rebound, then the one the collision forced
  EXPECT_EQ(c.particle_collisions, 2);
  EXPECT_EQ(c.sub_step_hops, 1);
  const auto jumps = sys.gather_jumps();
  if (!Comm().is_root()) return;
  // Only grain 0's first jump, from its release to the rebound inside the step.
  ASSERT_EQ(jumps.size(), 1u);
  EXPECT_EQ(jumps[0].id, 0u);
  EXPECT_EQ(jumps[0].start_time, 0.0);
  EXPECT_LT(jumps[0].duration, s.dt);
}

// The layer profile behind the kinetic-theory collision check, by hand: two
// grains in flight in the same height bin, one resting on the crests.
TEST(LayerStatistics, SpinAndPairSpeedsByHand) {
  LayerStatistics layer;
  // id, x, y, z, u, v, w, omega_x, omega_y, omega_z
  const std::vector<std::array<double, 10>> rows = {
      {0, 1.0, 1.1, 1.0, 3.0, 1.0, 0.0, 0.0, 0.0, -2.0},
      {1, 5.0, 1.2, 2.0, 6.0, -3.0, 0.0, 0.0, 1.0, -4.0},
      {2, 9.0, 0.5, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
  layer.sample(rows);
  toml::table out;
  layer.write(out);
  EXPECT_DOUBLE_EQ(out["spin_z_abs_mean"].as_floating(), 3.0); // the two in flight
  EXPECT_DOUBLE_EQ(out["spin_y_abs_mean"].as_floating(), 0.5);
  EXPECT_DOUBLE_EQ(out["spin_abs_mean"].as_floating(), 0.5 * (2.0 + std::sqrt(17.0)));
  const auto& l = out["layer"].as_table();
  // Centres 0.6 and 0.7 d above the resting level: bin 2 (0.5-0.75 d up).
  EXPECT_DOUBLE_EQ(l.at("grains").as_array().at(2).as_floating(), 2.0);
  EXPECT_DOUBLE_EQ(l.at("vrel_mean").as_array().at(2).as_floating(), 5.0); // |(3, -4, 0)|
  EXPECT_DOUBLE_EQ(l.at("grains").as_array().at(0).as_floating(), 1.0);    // the resting one
}

// The wet restitution against its formula (Legendre et al. 2006): a normal
// impact on a frictionless flat bed rebounds at e_dry exp(-35 / St) of its
// speed, St = s Re* |u_n| / 9; dry when the rule is off; two grains by their
// normal speed of approach.
TEST(BedCollision, WetRestitutionFollowsTheStokesNumber) {
  ParticleParams p;
  p.forces = ForceSet::from_names({"weight", "drag", "basset"});
  p.basset_reset = BassetReset::WetRestitution;
  const ImpactRestitution wet = p.impact_restitution();
  const double per_speed = p.s() * p.re_star() / 9.0;
  for (const double speed : {0.5, 2.0, 5.0, 20.0}) {
    SphereState g{Vec3(0.0, -speed, 0.0), Vec3::Zero()};
    wall_rebound(g, Vec3(0, -1, 0), wet, 0.0);
    const double expected = p.restitution * std::exp(-35.0 / (per_speed * speed));
    EXPECT_NEAR(g.velocity.y(), expected * speed, 1e-12 * speed) << "speed " << speed;
    SphereState a{Vec3(speed, 0.0, 0.0), Vec3::Zero()}, b{Vec3::Zero(), Vec3::Zero()};
    binary_collision(a, b, Vec3::UnitX(), wet, 0.0);
    EXPECT_NEAR(b.velocity.x() - a.velocity.x(), expected * speed, 1e-12 * speed);
  }
  p.basset_reset = BassetReset::AtCollision;
  EXPECT_FALSE(p.impact_restitution().is_wet());
  EXPECT_EQ(p.impact_restitution().at(3.0), p.restitution);
}

namespace {
// Fluid moving down at 10 u* everywhere (a flow that carries the grain toward
// the bed with no slip).
class FallingFluid final : public FlowSampler {
public:
  using FlowSampler::sample;
  [[nodiscard]] FluidSample sample(const Vec3&, double, const SampleNeeds&) const override {
    FluidSample f;
    f.u = f.u_top = f.u_bottom = Vec3(0.0, -10.0, 0.0);
    return f;
  }
  [[nodiscard]] const char* name() const override { return "falling"; }
  [[nodiscard]] bool steady_and_uniform() const override { return true; }
};

// One grain with the Basset force alone (no weight, no drag) carried at the
// fluid's 10 u* from 0.3 d above the contact level onto a flat frictionless bed
// (e = 0.5): no slip, so no force, until the rebound at 0.03 d/u* inside the
// step of h = 0.1 d/u*. Returns the system after that step.
// Grains with the Basset force alone over a flat frictionless bed (e = 0.5),
// no spin, the history by full quadrature.
ParticleRunSetup basset_only_flat_bed(double dt) {
  ParticleRunSetup s;
  s.params.tau_star = 0.05;
  s.params.forces = ForceSet::from_names({"basset"});
  s.params.restitution = 0.5;
  s.params.friction = 0.0;
  s.params.pocket_angle = 0.0;
  s.params.spin = false;
  s.basset_method = BassetMethod::Full;
  s.dt = dt;
  return s;
}

std::unique_ptr<ParticleSystem> one_rebound(BassetReset rule, const FlowSampler& flow) {
  ParticleRunSetup s = basset_only_flat_bed(0.1);
  s.params.basset_reset = rule;
  s.params.basset_initial_slip = rule != BassetReset::WetRestitution;
  auto sys = std::make_unique<ParticleSystem>(s, flow, MPI_COMM_WORLD);
  sys->add_particle(0, Vec3(0.5, kContactLevel + 0.3, 0.5), Vec3(0.0, -10.0, 0.0));
  sys->step();
  return sys;
}
} // namespace

// The history through one rebound, by hand. The slip is zero until the rebound
// at t_c = 0.03, which leaves the grain at e(10) 10 u* up, a slip w_b = (0, -10 -
// 10 e, 0); the step ends with the slip w_end. With r = h - t_c = 0.07 and g
// constant over each piece of history:
//   keep:            B = 2 (w_end - 0) / sqrt(h)  (the rebound's jump inside the
//                    step's slip change)
//   reset:           B = 2 (w_end - w_b) / sqrt(r) + w_b 2 (sqrt(1 + r/h) - sqrt(r/h)) / sqrt(h)
//                    (the initial-slip term of w_b from t_c)
//   wet_restitution: B = 2 (w_end - w_b) / sqrt(r), e the wet one.
TEST(BassetAtImpacts, HistoryThroughOneRebound) {
  const FallingFluid flow;
  const double h = 0.1, r = 0.07;
  for (const auto rule :
       {BassetReset::Keep, BassetReset::AtCollision, BassetReset::WetRestitution}) {
    const auto sys = one_rebound(rule, flow);
    ASSERT_EQ(sys->counters().bed_impacts, 1);
    if (sys->store().size() == 0) continue; // another rank holds the grain
    ParticleParams p;
    p.tau_star = 0.05;
    p.restitution = 0.5;
    p.forces = ForceSet::from_names({"basset"});
    p.basset_reset = rule;
    const double e = p.impact_restitution().at(10.0);
    const Vec3 w_b(0.0, -10.0 - 10.0 * e, 0.0);
    const Vec3 w_end = Vec3(0.0, -10.0, 0.0) - sys->store().velocity(0);
    const Vec3 b = sys->basset_history().integral(0);
    Vec3 expected;
    if (rule == BassetReset::Keep) {
      expected = 2.0 * w_end / std::sqrt(h);
    } else {
      expected = 2.0 * (w_end - w_b) / std::sqrt(r);
      if (rule == BassetReset::AtCollision)
        expected += w_b * 2.0 * (std::sqrt(1.0 + r / h) - std::sqrt(r / h)) / std::sqrt(h);
    }
    EXPECT_NEAR((b - expected).norm(), 0.0, 1e-9 * expected.norm()) << static_cast<int>(rule);
    // A history with the rebound in it pulls the grain back; restarted without
    // the initial-slip term, at constant slip it is empty.
    const double v_end = sys->store().velocity(0).y();
    if (rule == BassetReset::WetRestitution) {
      EXPECT_NEAR(v_end, 10.0 * e, 1e-12);
    } else {
      EXPECT_GT(v_end, 0.0);
      EXPECT_LT(v_end, 10.0 * e);
    }
    std::printf("[ rebound ] rule %d: e %.4f, rebound %.3f u*, after the step %.3f u*, B_y %.3f\n",
                static_cast<int>(rule), e, 10.0 * e, sys->store().velocity(0).y(), b.y());
  }
}

namespace {
// Fluid accelerating uniformly along x from rest: u_f = (2 t, 0, 0).
class AcceleratingFluid final : public FlowSampler {
public:
  using FlowSampler::sample;
  [[nodiscard]] FluidSample sample(const Vec3&, double t, const SampleNeeds&) const override {
    FluidSample f;
    f.u = f.u_top = f.u_bottom = Vec3(2.0 * t, 0.0, 0.0);
    f.dudt = Vec3(2.0, 0.0, 0.0);
    return f;
  }
  [[nodiscard]] const char* name() const override { return "accelerating"; }
};
} // namespace

// The history's integrand (particles.basset.integrand). A grain at rest, high
// above the bed, with the Basset force alone, in a fluid accelerating from
// rest: with the slip's rate d(u_f - u_p)/dt the history pushes it along x;
// with the thesis's du_p/dt alone it feels nothing and stays at rest, its
// history empty.
TEST(BassetAtImpacts, IntegrandOfTheSlipOrOfTheGrainsAcceleration) {
  const AcceleratingFluid flow;
  for (const bool grain_acceleration : {false, true}) {
    ParticleRunSetup s = basset_only_flat_bed(0.01);
    s.params.basset_initial_slip = false;
    s.params.basset_of_grain_acceleration = grain_acceleration;
    ParticleSystem sys(s, flow, MPI_COMM_WORLD);
    sys.add_particle(0, Vec3(0.5, 50.0, 0.5), Vec3::Zero());
    for (int n = 0; n < 50; ++n)
      sys.step();
    if (sys.store().size() == 0) continue;
    const double u = sys.store().velocity(0).x();
    if (grain_acceleration) {
      EXPECT_EQ(u, 0.0);
      EXPECT_EQ(sys.basset_history().integral(0).norm(), 0.0);
    } else {
      EXPECT_GT(u, 0.05); // pushed along by the fluid's acceleration (u_f = 1 u* at the end)
      EXPECT_LT(u, 1.0);
    }
  }
}
