// Properties of the full turbulent step: energy conservation of the discrete
// convection, the Smagorinsky viscosity of a known shear, the fused substep.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <vector>

#include "core/halo.hpp"
#include "flow/eddy_viscosity.hpp"
#include "flow/initial_condition.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/projection.hpp"
#include "flow/roughness_forcing.hpp"
#include "flow_test_utils.hpp"
#include "order_check.hpp"

using namespace salto;

namespace {
double kinetic_energy(const ChannelGrid& g, const FlowState& s) {
  double e = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double v2 = j > 0 ? s.v(i, j, k) * s.v(i, j, k) * g.dyf(j) : 0.0;
        e += 0.5 *
             (s.u(i, j, k) * s.u(i, j, k) * g.dyc(j) + v2 + s.w(i, j, k) * s.w(i, j, k) * g.dyc(j));
      }
  return Comm().sum(e) * g.dx * g.dz;
}

double energy_drift(double dt, int steps, XzScheme scheme = XzScheme::Fd2) {
  const Comm c;
  GridSpec s;
  s.nx = 16;
  s.ny = 16;
  s.nz = 16;
  s.stretching = 1.2;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 1e12; // inviscid
  p.sgs = false;
  p.implicit_y_diffusion = false;
  p.bottom = p.top = WallCondition::FreeSlip; // impermeable walls, no viscous stress
  p.scheme = scheme;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"turbulent", 1.0, 3});
  flow.state().dpdx_drive = 0.0;
  // Keep only the perturbations, scaled to unit size, so they drive the convection.
  const double mean_u = flow.bulk_velocity();
  FlowState& st = flow.state();
  double vmax = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        st.u(i, j, k) -= mean_u;
        vmax = std::max({vmax, std::abs(st.u(i, j, k)), std::abs(st.v(i, j, k))});
      }
  vmax = c.max(vmax);
  for (Field3* f : {&st.u, &st.v, &st.w})
    for (std::size_t q = 0; q < f->size(); ++q)
      f->data()[q] /= vmax;
  flow.project();
  const double e0 = kinetic_energy(g, flow.state());
  for (int n = 0; n < steps; ++n)
    flow.step_with_dt(dt);
  return std::abs(kinetic_energy(g, flow.state()) - e0) / e0;
}
} // namespace

TEST(Channel, InviscidEnergyConservedToTimeError) {
  // Central convection conserves energy exactly in space; what is left is the
  // RK3 dissipation: dt^4 per step for a third-order scheme, dt^3 over a fixed time.
  const double d1 = energy_drift(0.02, 10), d2 = energy_drift(0.01, 20);
  const double order = test::observed_order(d1, d2);
  if (Comm().is_root())
    std::printf("[ energy ] relative KE change over t = 0.2: dt=0.02 %.3e, dt=0.01 %.3e "
                "(order %.2f)\n",
                d1, d2, order);
  EXPECT_LT(d1, 1e-3);
  EXPECT_TRUE(test::order_within(order, 3.0)); // RK3's dissipation over a fixed time
}

TEST(Channel, SpectralInviscidEnergyConservedToTimeError) {
  // The spectral scheme conserves energy in space too (XzScheme tests): the
  // drift is RK3's alone. Compact6's divergence form does not: its drift
  // stays as dt falls.
  const double d1 = energy_drift(0.02, 10, XzScheme::Spectral),
               d2 = energy_drift(0.01, 20, XzScheme::Spectral);
  const double c1 = energy_drift(0.02, 10, XzScheme::Compact6),
               c2 = energy_drift(0.01, 20, XzScheme::Compact6);
  const double order = test::observed_order(d1, d2);
  if (Comm().is_root())
    std::printf("[ energy ] relative KE change over t = 0.2, dt = 0.02 / 0.01: spectral %.3e / "
                "%.3e (order %.2f), compact6 %.3e / %.3e (order %.2f)\n",
                d1, d2, order, c1, c2, test::observed_order(c1, c2));
  EXPECT_LT(d1, 1e-3);
  EXPECT_TRUE(test::order_within(order, 3.0));
}

TEST(Channel, SmagorinskyViscosityOfUniformShear) {
  const Comm c;
  GridSpec s;
  s.nx = 8;
  s.ny = 16;
  s.nz = 8;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 100.0;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  const double shear = 3.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        flow.state().u(i, j, k) = shear * g.yc(j);
  flow.apply_boundary_conditions();
  EddyViscosity sgs(g, p.eddy_viscosity);
  const double u_tau = 1.0;
  sgs.update(flow.state(), p.nu(), u_tau, MPI_COMM_WORLD);
  // Away from the walls (j = 2..ny-3) the edge average sees the uniform shear.
  double worst = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 2; j < g.ny - 2; ++j) {
      const double yplus = std::min(g.yc(j), 2 - g.yc(j)) * u_tau / p.nu();
      const double delta = std::cbrt(g.dx * g.dyc(j) * g.dz);
      const double l =
          p.eddy_viscosity.cs * delta * (1 - std::exp(-yplus / p.eddy_viscosity.a_plus));
      const double expected = l * l * shear; // |S| = sqrt(2 * 2 (shear/2)^2) = shear
      for (int i = 0; i < g.nx; ++i)
        worst = std::max(worst, std::abs(sgs.nu_t()(i, j, k) - expected) / expected);
    }
  EXPECT_LT(worst, 1e-12);
}

namespace {
// nu_t of the WALE model for the velocity set by `fill` (interior; the walls
// and ghosts from the boundary conditions).
Field3 wale_nu_t(const ChannelGrid& g, const std::function<void(FlowState&)>& fill) {
  FlowParams p;
  p.re_tau = 100.0;
  p.eddy_viscosity.model = SgsModel::Wale;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  fill(flow.state());
  flow.apply_boundary_conditions();
  EddyViscosity sgs(g, p.eddy_viscosity);
  sgs.update(flow.state(), p.nu(), 1.0, MPI_COMM_WORLD);
  return sgs.nu_t();
}
} // namespace

TEST(Channel, WaleViscosityVanishesInPureShear) {
  // g = G e_x e_y: g.g = 0, so Sd = 0 and nu_t = 0 whatever the shear (the
  // Smagorinsky viscosity of the same flow is (C_s Delta)^2 G).
  const Comm c;
  GridSpec s;
  s.nx = 8, s.ny = 16, s.nz = 8, s.stretching = 1.5;
  const ChannelGrid g(s, c.rank(), c.size());
  const Field3 nu_t = wale_nu_t(g, [&](FlowState& st) {
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          st.u(i, j, k) = 3.0 * g.yc(j);
  });
  double worst = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny - 2; ++j) // the top wall's mirror breaks the uniform shear
      for (int i = 0; i < g.nx; ++i)
        worst = std::max(worst, std::abs(nu_t(i, j, k)));
  worst = c.max(worst);
  EXPECT_EQ(worst, 0.0);
}

TEST(Channel, WaleViscosityGrowsAsYCubedAtTheWall) {
  // A no-slip near-wall field with its Taylor behaviour: u, w ~ y, v ~ y^2,
  // varying in x and z. Sd:Sd ~ y^2 against S:S ~ 1, so nu_t / (C_w Delta)^2
  // ~ y^3 (Nicoud & Ducros 1999); the log slope over the first cells.
  const Comm c;
  GridSpec s;
  s.nx = 16, s.ny = 96, s.nz = 16;
  s.stretching = stretching_for_first_cell(s.ny, 2e-3);
  const ChannelGrid g(s, c.rank(), c.size());
  const double kx = 2 * M_PI / g.lx, kz = 2 * M_PI / g.lz;
  const Field3 nu_t = wale_nu_t(g, [&](FlowState& st) {
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          st.u(i, j, k) = g.yc(j) * std::cos(kz * g.z_centre(k));
          st.w(i, j, k) = g.yc(j) * std::sin(kx * g.x_centre(i));
          st.v(i, j, k) = g.y_face[j] * g.y_face[j] * std::cos(kx * g.x_centre(i));
        }
  });
  std::vector<double> mean(4, 0.0);
  for (int j = 0; j < 4; ++j) {
    double sum = 0.0;
    for (int k = 0; k < g.nz_local; ++k)
      for (int i = 0; i < g.nx; ++i)
        sum += nu_t(i, j, k);
    const double delta2 = std::pow(0.325 * std::cbrt(g.dx * g.dyc(j) * g.dz), 2);
    mean[j] = c.sum(sum) / (g.nx * g.nz) / delta2;
  }
  const double slope = std::log(mean[3] / mean[0]) / std::log(g.yc(3) / g.yc(0));
  if (c.is_root())
    std::printf("[ wale ] nu_t/(C_w Delta)^2 at y = %.2e..%.2e: %.3e..%.3e, slope %.3f\n", g.yc(0),
                g.yc(3), mean[0], mean[3], slope);
  EXPECT_NEAR(slope, 3.0, 0.1);
}

namespace {
GridSpec small_stretched_grid();
} // namespace

TEST(Channel, DynamicCoefficientVanishesForAParallelShearFlow) {
  // u = u(y) only: the x-z test filter leaves it unchanged, so L = 0 while
  // M != 0, and C = 0 (Smagorinsky would give (C_s Delta)^2 |S|).
  const Comm c;
  GridSpec s;
  s.nx = 8, s.ny = 16, s.nz = 8, s.stretching = 1.5;
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 100.0;
  p.eddy_viscosity.model = SgsModel::Dynamic;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        flow.state().u(i, j, k) = g.yc(j) * (2.0 - g.yc(j)) * (1.0 + g.yc(j));
  flow.apply_boundary_conditions();
  EddyViscosity sgs(g, p.eddy_viscosity);
  sgs.update(flow.state(), p.nu(), 1.0, MPI_COMM_WORLD);
  double worst = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        worst = std::max(worst, std::abs(sgs.nu_t()(i, j, k)));
  EXPECT_EQ(c.max(worst), 0.0);
}

TEST(Channel, DynamicCoefficientIsAmplitudeFreeAndPositiveInTurbulence) {
  // L and M are both quadratic in u, so C(y) is the same for u and 3 u, and
  // nu_t = C Delta^2 |S| triples; on the turbulent initial field C > 0 in the
  // core, of the order of C_s^2 = 0.01.
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  FlowParams p;
  p.re_tau = 180.0;
  p.eddy_viscosity.model = SgsModel::Dynamic;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"turbulent", 0.5, 7});
  EddyViscosity sgs(g, p.eddy_viscosity);
  sgs.update(flow.state(), p.nu(), 1.0, MPI_COMM_WORLD);
  const std::vector<double> c1 = sgs.dynamic_coefficient();
  const Field3 nu1 = sgs.nu_t();
  for (Field3* f : {&flow.state().u, &flow.state().v, &flow.state().w})
    for (std::size_t q = 0; q < f->size(); ++q)
      f->data()[q] *= 3.0;
  sgs.update(flow.state(), p.nu(), 1.0, MPI_COMM_WORLD);
  double worst_c = 0.0, worst_nu = 0.0, core = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    worst_c = std::max(worst_c, std::abs(sgs.dynamic_coefficient()[j] - c1[j]));
    if (std::abs(g.yc(j) - 1.0) < 0.5) core = std::max(core, c1[j]);
  }
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        worst_nu = std::max(worst_nu, std::abs(sgs.nu_t()(i, j, k) - 3.0 * nu1(i, j, k)) /
                                          std::max(nu1(i, j, k), 1e-300));
  worst_nu = c.max(worst_nu);
  if (c.is_root())
    std::printf("[ dynamic ] largest C in the core %.4f; C(3u) - C(u) %.1e; nu_t(3u)/3 nu_t(u) - 1 "
                "%.1e\n",
                core, worst_c, worst_nu);
  EXPECT_LT(worst_c, 1e-12);
  EXPECT_LT(worst_nu, 1e-10);
  EXPECT_GT(core, 1e-3);
  EXPECT_LT(core, 0.1);
}

namespace {
GridSpec small_stretched_grid() {
  GridSpec s;
  s.nx = 16, s.ny = 24, s.nz = 16, s.stretching = 2.0;
  return s;
}

std::unique_ptr<ChannelFlow> developed_flow(const ChannelGrid& g, Driving driving) {
  FlowParams p;
  p.re_tau = 180.0;
  p.driving = driving;
  if (driving == Driving::FlowRate) p.u_bulk_target = dean_bulk_velocity(p.re_tau);
  auto flow = std::make_unique<ChannelFlow>(g, p, MPI_COMM_WORLD);
  set_initial_condition(*flow, {"turbulent", 0.3, 5});
  for (int n = 0; n < 3; ++n)
    flow->step_with_dt(0.002);
  return flow;
}
} // namespace

TEST(Projection, ExtraProjectionAddsItsPressureToTheStepsPressure) {
  // u + G psi projected again: the velocity comes back and the pressure gains
  // psi / dt (to a constant), the pressure that would have removed G psi over
  // the step. (It used to be reset to zero, so fields.h5 showed p = 0.)
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  const auto owned = developed_flow(g, Driving::PressureGradient);
  ChannelFlow& flow = *owned;
  FlowState& st = flow.state();
  const Field3 p_step = st.p, u_step = st.u;
  Field3 psi(g.nx, g.ny, g.nz_local);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        psi(i, j, k) = 1e-3 * std::cos(2 * M_PI * g.x_centre(i) / g.lx) * std::cos(g.yc(j)) *
                       std::sin(2 * M_PI * g.z_centre(k) / g.lz + 0.4);
  exchange_halo(psi, MPI_COMM_WORLD);
  subtract_gradient(g, psi, -1.0, st); // u += G psi
  flow.project();
  const double dt = flow.last_dt();
  double shift = 0.0, worst_p = 0.0, worst_u = 0.0, scale = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    double sum = 0.0, cells = 0.0;
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double d = st.p(i, j, k) - p_step(i, j, k) - psi(i, j, k) / dt;
          if (pass == 0) {
            sum += d, cells += 1.0;
          } else {
            worst_p = std::max(worst_p, std::abs(d - shift));
            scale = std::max(scale, std::abs(psi(i, j, k) / dt));
            worst_u = std::max(worst_u, std::abs(st.u(i, j, k) - u_step(i, j, k)));
          }
        }
    if (pass == 0) shift = c.sum(sum) / c.sum(cells);
  }
  worst_p = c.max(worst_p), worst_u = c.max(worst_u), scale = c.max(scale);
  if (c.is_root())
    std::printf("[ extra projection ] p - p_step - psi/dt: %.1e of %.1e; u restored to %.1e\n",
                worst_p, scale, worst_u);
  EXPECT_LT(worst_p, 1e-9 * scale);
  EXPECT_LT(worst_u, 1e-12);
}

TEST(Projection, ExtraProjectionShiftReachesTheFlowRateDrive) {
  // Momentum taken out uniformly after the step (as grains take it): holding
  // the flow rate puts it back, and the drive grows by what that takes per
  // unit time, so the next step starts from the right gradient.
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  const auto owned = developed_flow(g, Driving::FlowRate);
  ChannelFlow& flow = *owned;
  const double drive = flow.state().dpdx_drive, delta = 0.01;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        flow.state().u(i, j, k) -= delta;
  flow.project();
  const double grown = flow.state().dpdx_drive - drive;
  if (c.is_root())
    std::printf("[ extra projection ] drive %.6f -> %.6f: +%.6e, expected %.6e\n", drive,
                flow.state().dpdx_drive, grown, delta / flow.last_dt());
  EXPECT_NEAR(grown, delta / flow.last_dt(), 1e-9 * delta / flow.last_dt());
  EXPECT_NEAR(flow.bulk_velocity(), flow.params().u_bulk_target, 1e-12);
}

namespace {
// Every interior node of a and b equal to the bit (v from row 1: the bottom
// wall's v is no unknown).
void expect_same_bits(const ChannelGrid& g, const MomentumRhs& a, const MomentumRhs& b,
                      const char* what) {
  long long differ = 0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        differ += a.u(i, j, k) != b.u(i, j, k);
        differ += a.w(i, j, k) != b.w(i, j, k);
        if (j > 0) differ += a.v(i, j, k) != b.v(i, j, k);
      }
  EXPECT_EQ(Comm().sum(static_cast<double>(differ)), 0.0) << what;
}
} // namespace

// The fd2 substep's fused pass (N and the update row by row, the new velocity
// in another buffer, N in place) against the separate passes it replaces:
// convection_and_diffusion with the SGS divergence, the roughness drag, the
// in-place rk_explicit_update. Same arithmetic in the same order: same bits,
// with the wall-normal diffusion implicit (Crank-Nicolson half explicit) and
// fully explicit, on a turbulent stretched-grid field with all terms active.
TEST(Channel, FusedSubstepGivesTheBitsOfTheSeparatePasses) {
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  const auto flow = developed_flow(g, Driving::PressureGradient);
  const FlowState& s = flow->state();
  const double nu = flow->params().nu();
  EddyViscosity sgs(g, SgsParams{});
  sgs.update(s, nu, 1.0, MPI_COMM_WORLD);
  const RoughnessForcing roughness(g, RoughnessParams{0.15, 4.0});
  MomentumRhs n_prev(g);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        n_prev.u(i, j, k) = std::sin(0.7 * i + 0.3 * j + 1.1 * (k + g.k0));
        n_prev.v(i, j, k) = j > 0 ? std::cos(0.5 * i - 0.2 * j + 0.9 * (k + g.k0)) : 0.0;
        n_prev.w(i, j, k) = std::sin(0.4 * i + 0.8 * j - 0.6 * (k + g.k0));
      }
  for (const bool implicit_y : {true, false}) {
    const RkUpdate rk{0.003, 5.0 / 12.0, -17.0 / 60.0, implicit_y ? 0.5 * (8.0 / 60.0) * nu : 0.0,
                      1.0 * (8.0 / 60.0)};
    const ExplicitTerms terms{nu, !implicit_y, &sgs, &roughness};
    MomentumRhs separate_n(g);
    convection_and_diffusion(g, s, nu, terms.include_y_diffusion, separate_n, &sgs);
    roughness.add(s, separate_n);
    FlowState separate(s);
    rk_explicit_update(g, rk, separate_n, n_prev, separate);
    MomentumRhs fused_n(n_prev), fused_velocity(g);
    fused_explicit_substep(g, s, terms, rk, fused_n, fused_velocity);
    MomentumRhs separate_velocity(g);
    separate_velocity.u = separate.u;
    separate_velocity.v = separate.v;
    separate_velocity.w = separate.w;
    expect_same_bits(g, separate_n, fused_n, implicit_y ? "N, implicit y" : "N, explicit y");
    expect_same_bits(g, separate_velocity, fused_velocity,
                     implicit_y ? "velocity, implicit y" : "velocity, explicit y");
    // The update did something: the new velocity is not the old.
    double change = 0.0;
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          change = std::max(change, std::abs(fused_velocity.u(i, j, k) - s.u(i, j, k)));
    EXPECT_GT(c.max(change), 1e-4);
  }
}
