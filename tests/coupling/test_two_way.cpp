// Two-way coupling: the momentum the grains lose to drag and the other fluid
// forces is found in the fluid, to round-off (periodic x, z, free-slip walls,
// no driving, so nothing else changes the total x and z momentum).
#include <gtest/gtest.h>

#include "core/mpi_comm.hpp"
#include "coupling/grains_in_flow.hpp"
#include "coupling/momentum_source.hpp"
#include "flow/initial_condition.hpp"

using namespace salto;

TEST(TwoWay, FluidAndGrainMomentumBalance) {
  const Comm c;
  const CaseFile scene = CaseFile::from_string(R"(
[flow]
re_tau = 180.0
[flow.grid]
nx = 16
ny = 24
nz = 16
[flow.walls]
bottom = "free_slip"
top = "free_slip"
[flow.sgs]
model = "none"
[particles]
count = 300
two_way = true
forces = ["drag", "lift", "magnus", "added_mass", "fluid_acceleration", "basset"]
dt = 0.01
seed_floor = 5.0
seed_height = 12.0
launch_u = 5.0
launch_v = 0.5
)");
  const ChannelGrid grid(grid_spec_from_case(scene), c.rank(), c.size());
  ChannelFlow flow(grid, flow_params_from_case(scene), MPI_COMM_WORLD);
  set_initial_condition(flow, {"rest", 0.0, 1});
  flow.state().dpdx_drive = 0.0; // no driving
  GrainsInFlow grains(scene, grid, 180.0, MPI_COMM_WORLD);
  grains.step(flow); // releases the grains
  const double d_over_h = grains.setup().params.re_star() / 180.0;
  const double vp = M_PI / 6.0 * std::pow(d_over_h, 3), s = grains.setup().params.s();
  auto grain_momentum = [&] {
    const ParticleStore& st = grains.system()->store();
    Vec3 m = Vec3::Zero();
    for (std::size_t p = 0; p < st.size(); ++p)
      m += s * vp * st.velocity(p);
    return Vec3(c.sum(m.x()), c.sum(m.y()), c.sum(m.z()));
  };
  const Vec3 total0 = fluid_momentum(flow) + grain_momentum();
  for (int n = 0; n < 30; ++n) {
    flow.step_with_dt(0.002);
    grains.step(flow);
  }
  const Vec3 total = fluid_momentum(flow) + grain_momentum();
  const double scale = std::abs(total0.x());
  const auto counters = grains.system()->counters();
  if (c.is_root())
    std::printf("[ two-way ] x momentum: start %.15e, after 30 steps %.15e (rel. %.1e); "
                "z change %.1e; to fluid %.4e; %lld bed impacts\n",
                total0.x(), total.x(), std::abs(total.x() - total0.x()) / scale,
                std::abs(total.z() - total0.z()) / scale, grains.momentum_to_fluid().x(),
                counters.bed_impacts);
  ASSERT_EQ(counters.bed_impacts, 0); // the balance excludes bed contacts by design
  EXPECT_GT(grains.momentum_to_fluid().x(), 0.05 * scale); // a real exchange happened
  EXPECT_LT(std::abs(total.x() - total0.x()) / scale, 1e-12);
  EXPECT_LT(std::abs(total.z() - total0.z()) / scale, 1e-12);
}

TEST(TwoWay, AGrainTallerThanTheRowsSpreadsOverTheRowsItSpans) {
  const std::vector<double> rows = {-0.5, 0.5, 1.0, 1.5, 3.0, 6.0};
  auto sum = [](const std::vector<std::pair<int, double>>& w) {
    double t = 0.0;
    for (const auto& [j, x] : w)
      t += x;
    return t;
  };
  // A point: the linear interpolation weights.
  const auto point = averaged_linear_weights(rows, 1.2, 1.2);
  ASSERT_EQ(point.size(), 2U);
  EXPECT_EQ(point[0].first, 2);
  EXPECT_NEAR(point[0].second, 0.6, 1e-15);
  EXPECT_NEAR(point[1].second, 0.4, 1e-15);
  // A grain over [0.5, 1.5]: the hats of nodes 1, 2, 3 averaged over it,
  // by hand: half of node 1's hat, all of node 2's, half of node 3's, over a width of 1.
  const auto tall = averaged_linear_weights(rows, 0.5, 1.5);
  ASSERT_EQ(tall.size(), 3U);
  EXPECT_NEAR(tall[0].second, 0.25, 1e-15); // node 1: its half-hat on [0.5, 1]
  EXPECT_NEAR(tall[1].second, 0.5, 1e-15);  // node 2: its whole hat
  EXPECT_NEAR(tall[2].second, 0.25, 1e-15); // node 3: its half-hat on [1, 1.5]
  EXPECT_NEAR(sum(tall), 1.0, 1e-15);
  // Any span sums to one, also past the end nodes.
  for (const auto& [lo, hi] : {std::pair{-1.0, 0.7}, std::pair{0.9, 5.0}, std::pair{2.0, 9.0}})
    EXPECT_NEAR(sum(averaged_linear_weights(rows, lo, hi)), 1.0, 1e-14) << lo << " " << hi;
  // A short span reduces to the point's weights.
  const auto thin = averaged_linear_weights(rows, 1.2 - 1e-9, 1.2 + 1e-9);
  EXPECT_NEAR(thin[0].second, 0.6, 1e-9);
}
