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
