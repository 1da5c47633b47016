// Laminar Poiseuille flow from rest: the steady state matches the parabola
// u = Re_tau y (2 - y) / 2 and the error falls at second order in ny, on a
// uniform and on a stretched grid.
#include <gtest/gtest.h>

#include "flow/initial_condition.hpp"
#include "flow_test_utils.hpp"
#include "order_check.hpp"

using namespace salto;

namespace {
double poiseuille_error(int ny, double first_cell_dy) {
  const Comm c;
  GridSpec s;
  s.nx = 4;
  s.nz = 4;
  s.ny = ny;
  // One tanh map for all ny, so refinement keeps the grid's shape.
  s.stretching = first_cell_dy > 0 ? stretching_for_first_cell(32, first_cell_dy) : 0;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 10.0;
  p.sgs = false;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"rest", 0.0, 1});
  // Slowest mode decays as exp(-pi^2 t / (4 Re_tau)): 1e-12 by t = 112.
  test::run_to(flow, 120.0, 0.05);
  const double umax = 0.5 * p.re_tau;
  return test::max_error(g, flow.state().u, test::At::UFace,
                         [&](double, double y, double) { return 0.5 * p.re_tau * y * (2 - y); }) /
         umax;
}
} // namespace

class Poiseuille : public ::testing::TestWithParam<double> {};

TEST_P(Poiseuille, SecondOrderInY) {
  const double dy1 = GetParam();
  const double e16 = poiseuille_error(16, dy1), e32 = poiseuille_error(32, dy1),
               e64 = poiseuille_error(64, dy1);
  const double order = test::observed_order(e32, e64);
  if (Comm().is_root())
    std::printf("[ poiseuille %s ] relative max errors ny=16,32,64: %.3e %.3e %.3e; order %.3f\n",
                dy1 > 0 ? "stretched" : "uniform", e16, e32, e64, order);
  EXPECT_LT(e32, 5e-3);
  EXPECT_TRUE(test::order_within(test::observed_order(e16, e32), 2.0));
  EXPECT_TRUE(test::order_within(order, 2.0));
}

// 0: uniform grid; 0.02: tanh grid with the wall cell at 0.02 h for ny = 32.
INSTANTIATE_TEST_SUITE_P(Grids, Poiseuille, ::testing::Values(0.0, 0.02));

TEST(Poiseuille, ConstantFlowRateHoldsBulkAndFindsTheGradient) {
  // Laminar flow held at U_b = 2: the steady gradient is -dP/dx = 3 nu U_b / h^2.
  const Comm c;
  GridSpec s;
  s.nx = 4;
  s.nz = 4;
  s.ny = 64;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 10.0;
  p.sgs = false;
  p.driving = Driving::FlowRate;
  p.u_bulk_target = 2.0;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"rest", 0.0, 1});
  flow.project(); // puts the flow at the target bulk velocity
  double worst_bulk = 0.0;
  for (int n = 0; n < 2400; ++n) {
    flow.step_with_dt(0.05);
    worst_bulk = std::max(worst_bulk, std::abs(flow.bulk_velocity() - 2.0));
  }
  const double expected = 3.0 * p.nu() * 2.0;
  const double rel = std::abs(flow.state().dpdx_drive - expected) / expected;
  if (c.is_root())
    std::printf("[ flow rate ] max |U_b - 2| = %.2e; -dP/dx = %.6f vs 3 nu U_b = %.6f (%.2e)\n",
                worst_bulk, flow.state().dpdx_drive, expected, rel);
  EXPECT_LT(worst_bulk, 1e-12);
  EXPECT_LT(rel, 1e-3); // the second-order wall error at ny = 64
}

TEST(RoughPoiseuille, DriveBalancesWallShearAndLayerDrag) {
  // Laminar flow with the parametric roughness layer (h_r = 0.2 h, alpha = 2):
  // at the steady state the drive over the channel height (2 h u_tau^2 per
  // unit wall area) is carried by the shear at the two walls plus the drag
  // of the two layers, to round-off, and the layer slows the flow.
  const Comm c;
  GridSpec s;
  s.nx = 4, s.nz = 4, s.ny = 32;
  s.stretching = stretching_for_first_cell(32, 0.02);
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 10.0;
  p.sgs = false;
  ChannelFlow smooth(g, p, MPI_COMM_WORLD);
  p.roughness = {0.2, 2.0};
  ChannelFlow rough(g, p, MPI_COMM_WORLD);
  for (ChannelFlow* f : {&smooth, &rough}) {
    set_initial_condition(*f, {"rest", 0.0, 1});
    test::run_to(*f, 120.0, 0.05);
  }
  ASSERT_NE(rough.roughness(), nullptr);
  const double drag = rough.roughness()->wall_parallel_drag(rough.state(), MPI_COMM_WORLD);
  const double shear = 2.0 * rough.wall_shear();
  const double drive = 2.0 * rough.state().dpdx_drive;
  const double ub_rough = rough.bulk_velocity(), ub_smooth = smooth.bulk_velocity();
  if (c.is_root())
    std::printf("[ rough laminar ] drive %.12f = wall shear %.12f + layer drag %.12f "
                "(residual %.1e); U_bulk %.4f vs smooth %.4f\n",
                drive, shear, drag, drive - shear - drag, ub_rough, ub_smooth);
  EXPECT_GT(drag, 0.2 * drive); // the layer takes a real share
  EXPECT_NEAR(shear + drag, drive, 1e-9 * drive);
  EXPECT_LT(ub_rough, 0.9 * ub_smooth);
}
