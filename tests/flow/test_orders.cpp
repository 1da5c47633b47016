// Spatial and temporal order of the discrete scheme on exact solutions:
// - an advected, decaying Taylor-Green vortex in the x-z plane (free-slip
//   walls): convection, x/z diffusion and pressure;
// - a decaying wall-normal mode u = sin(pi y / 2) exp(-nu pi^2 t / 4) between
//   no-slip walls: the Crank-Nicolson wall-normal diffusion.
#include <gtest/gtest.h>

#include "flow_test_utils.hpp"
#include "order_check.hpp"

using namespace salto;

namespace {
constexpr double kU0 = 1.0;  // advection speed of the vortex
constexpr double kNu = 0.05; // viscosity of the vortex test
constexpr double kTEnd = 0.5;

struct VortexErrors {
  double u, w;
};

VortexErrors taylor_green_error(int n, double dt) {
  const Comm c;
  GridSpec s;
  s.nx = n;
  s.nz = n;
  s.ny = 4;
  s.lx = s.lz = 2.0 * M_PI;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 1.0 / kNu;
  p.sgs = false;
  p.bottom = p.top = WallCondition::FreeSlip;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  flow.state().dpdx_drive = 0.0;
  auto u_exact = [](double t) {
    return [t](double x, double, double z) {
      return kU0 + std::sin(x - kU0 * t) * std::cos(z) * std::exp(-2 * kNu * t);
    };
  };
  auto w_exact = [](double t) {
    return [t](double x, double, double z) {
      return -std::cos(x - kU0 * t) * std::sin(z) * std::exp(-2 * kNu * t);
    };
  };
  FlowState& st = flow.state();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        st.u(i, j, k) = u_exact(0)(g.x_face(i), 0, g.z_centre(k));
        st.w(i, j, k) = w_exact(0)(g.x_centre(i), 0, g.z_face(k));
      }
  flow.apply_boundary_conditions();
  test::run_to(flow, kTEnd, dt);
  return {test::max_error(g, st.u, test::At::UFace, u_exact(kTEnd)),
          test::max_error(g, st.w, test::At::WFace, w_exact(kTEnd))};
}

double wall_mode_error(int ny, double dt, bool implicit) {
  const Comm c;
  GridSpec s;
  s.nx = 4;
  s.nz = 4;
  s.ny = ny;
  s.stretching = 1.5;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 1.0; // nu = 1
  p.sgs = false;
  p.implicit_y_diffusion = implicit;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  flow.state().dpdx_drive = 0.0;
  auto exact = [](double t) {
    return [t](double, double y, double) {
      return std::sin(M_PI * y / 2) * std::exp(-M_PI * M_PI * t / 4);
    };
  };
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        flow.state().u(i, j, k) = exact(0)(0, g.yc(j), 0);
  flow.apply_boundary_conditions();
  test::run_to(flow, 0.4, dt);
  return test::max_error(g, flow.state().u, test::At::UFace, exact(0.4));
}
} // namespace

TEST(Orders, TaylorGreenSpatialSecondOrder) {
  // dt small enough that the time error is far below the space error.
  const auto e16 = taylor_green_error(16, 0.002), e32 = taylor_green_error(32, 0.002),
             e64 = taylor_green_error(64, 0.002);
  const double ou = test::observed_order(e32.u, e64.u), ow = test::observed_order(e32.w, e64.w);
  if (Comm().is_root())
    std::printf("[ taylor-green space ] u errors n=16,32,64: %.3e %.3e %.3e (order %.3f); "
                "w order %.3f\n",
                e16.u, e32.u, e64.u, ou, ow);
  EXPECT_TRUE(test::order_within(ou, 2.0, 0.1));
  EXPECT_TRUE(test::order_within(ow, 2.0, 0.1));
}

TEST(Orders, TaylorGreenTemporal) {
  // Same grid, decreasing dt: the difference from the exact solution minus
  // the (dt-independent) spatial error isolates the time error.
  const double e_ref = taylor_green_error(32, 0.0005).u;
  const double e1 = std::abs(taylor_green_error(32, 0.1).u - e_ref);
  const double e2 = std::abs(taylor_green_error(32, 0.05).u - e_ref);
  const double e3 = std::abs(taylor_green_error(32, 0.025).u - e_ref);
  const double order = test::observed_order(e2, e3);
  if (Comm().is_root())
    std::printf("[ taylor-green time ] |error - spatial error| dt=0.1,0.05,0.025: %.3e %.3e %.3e; "
                "order %.3f then %.3f\n",
                e1, e2, e3, test::observed_order(e1, e2), order);
  EXPECT_TRUE(test::order_within(order, 3.0)); // low-storage RK3
}

TEST(Orders, WallNormalDiffusionCrankNicolsonSecondOrderInTime) {
  const double ref = wall_mode_error(64, 0.0005, true);
  const double e1 = std::abs(wall_mode_error(64, 0.04, true) - ref);
  const double e2 = std::abs(wall_mode_error(64, 0.02, true) - ref);
  const double e3 = std::abs(wall_mode_error(64, 0.01, true) - ref);
  const double order = test::observed_order(e2, e3);
  if (Comm().is_root())
    std::printf("[ wall mode time ] CN: %.3e %.3e %.3e; order %.3f\n", e1, e2, e3, order);
  EXPECT_TRUE(test::order_within(order, 2.0));
}

TEST(Orders, WallNormalModeSpatialSecondOrder) {
  const double e16 = wall_mode_error(16, 0.0005, true), e32 = wall_mode_error(32, 0.0005, true),
               e64 = wall_mode_error(64, 0.0005, true);
  const double order = test::observed_order(e32, e64);
  if (Comm().is_root())
    std::printf("[ wall mode space ] ny=16,32,64: %.3e %.3e %.3e; order %.3f\n", e16, e32, e64,
                order);
  EXPECT_TRUE(test::order_within(order, 2.0));
}
