// Laminar Poiseuille flow from rest: the steady state matches the parabola
// u = Re_tau y (2 - y) / 2 and the error falls at second order in ny, on a
// uniform and on a stretched grid.
#include <gtest/gtest.h>

#include "flow/initial_condition.hpp"
#include "flow_test_utils.hpp"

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
  EXPECT_GT(test::observed_order(e16, e32), 1.8);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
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
