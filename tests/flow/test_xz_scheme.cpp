// The x-z schemes (flow.scheme): fd2 applied through its Fourier multipliers
// equals the stencils; convergence of the momentum terms on an exact
// solution; the convection's kinetic energy budget.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/case_schema.hpp"
#include "core/errors.hpp"
#include "core/halo.hpp"
#include "flow/channel_flow.hpp"
#include "flow/eddy_viscosity.hpp"
#include "flow/initial_condition.hpp"
#include "flow/projection.hpp"
#include "flow/xz_terms.hpp"
#include "flow_test_utils.hpp"

using namespace salto;

namespace {

double max_abs(const ChannelGrid& g, const Field3& f, int j0 = 0) {
  double m = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = j0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        m = std::max(m, std::abs(f(i, j, k)));
  return Comm().max(m);
}

double max_difference(const ChannelGrid& g, const Field3& a, const Field3& b) {
  double m = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        m = std::max(m, std::abs(a(i, j, k) - b(i, j, k)));
  return Comm().max(m);
}

// Random velocity of unit size, the same on any rank count (drawn by global index).
void random_velocity(const ChannelGrid& g, FlowState& s, WallCondition wall) {
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        std::mt19937_64 rng(static_cast<unsigned long>(((g.k0 + k) * g.ny + j) * g.nx + i));
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        s.u(i, j, k) = d(rng);
        s.v(i, j, k) = j > 0 ? d(rng) : 0.0;
        s.w(i, j, k) = d(rng);
      }
  apply_boundary_conditions(s, wall, wall, MPI_COMM_WORLD);
}

ChannelGrid small_grid(int nx, int ny, int nz, double lz = 1.5, double stretching = 1.4) {
  const Comm c;
  return ChannelGrid(test::channel_spec(nx, ny, nz, 2.0, lz, stretching), c.rank(), c.size());
}

} // namespace

// The scheme table is the one list of schemes: the case schema offers
// exactly its names for flow.scheme, and each name reads back as its scheme.
TEST(XzScheme, TheSchemaOffersTheTablesSchemes) {
  const KeySpec* spec = find_key_spec("flow.scheme");
  ASSERT_NE(spec, nullptr);
  std::vector<std::string> names;
  for (const auto& t : xz_scheme_table()) {
    names.emplace_back(t.name);
    EXPECT_EQ(xz_scheme_from_text(t.name), t.scheme);
    EXPECT_STREQ(xz_scheme_name(t.scheme), t.name);
  }
  EXPECT_EQ(spec->choices, names);
  EXPECT_THROW((void)xz_scheme_from_text("fd4"), InputError);
}

// WALE reads the scheme's x and z derivatives (the y ones stay the staggered
// differences): with fd2's multipliers the Fourier path gives the stencils'
// nu_t; with the spectral scheme's it differs, and vanishes in pure shear.
TEST(XzScheme, WaleReadsTheSchemesGradient) {
  const ChannelGrid g = small_grid(12, 10, 8);
  FlowState s(g);
  random_velocity(g, s, WallCondition::NoSlip);
  SgsParams sp;
  sp.model = SgsModel::Wale;
  const auto wale_on = [&](XzScheme scheme, EddyViscosity& sgs) {
    FftPoissonSolver pressure(g, MPI_COMM_WORLD, scheme);
    XzTerms xz(g, scheme, pressure, MPI_COMM_WORLD);
    XzStrain strain(g);
    xz.transform_velocity(s, false);
    xz.strain_derivatives(strain);
    sgs.update(s, 0.01, 1.0, MPI_COMM_WORLD, &strain);
  };
  EddyViscosity stencil(g, sp), fd2(g, sp), spectral(g, sp);
  stencil.update(s, 0.01, 1.0, MPI_COMM_WORLD);
  wale_on(XzScheme::Fd2, fd2);
  const double scale = max_abs(g, stencil.nu_t());
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(max_difference(g, stencil.nu_t(), fd2.nu_t()), 1e-13 * scale);
  wale_on(XzScheme::Spectral, spectral);
  EXPECT_GT(max_difference(g, stencil.nu_t(), spectral.nu_t()), 0.01 * scale);
  // u = u(y): pure shear, which WALE leaves without eddy viscosity.
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        s.u(i, j, k) = g.yc(j) * (2.0 - g.yc(j));
        s.v(i, j, k) = s.w(i, j, k) = 0.0;
      }
  apply_boundary_conditions(s, WallCondition::NoSlip, WallCondition::NoSlip, MPI_COMM_WORLD);
  wale_on(XzScheme::Spectral, spectral);
  EXPECT_LT(max_abs(g, spectral.nu_t()), 1e-12);
}

// The dynamic model reads the scheme's strain rates as Smagorinsky does: with
// fd2's multipliers the Fourier path gives the stencils' nu_t and C(y); with
// the spectral scheme C(y) is amplitude-free (L and M are both quadratic in
// u) and positive in the core of a turbulent field, of the order of C_s^2.
TEST(XzScheme, DynamicModelReadsTheSchemesStrain) {
  const ChannelGrid g = small_grid(16, 24, 16, 1.5, 2.0);
  FlowParams p;
  p.re_tau = 180.0;
  p.eddy_viscosity.model = SgsModel::Dynamic;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"turbulent", 0.5, 7});
  FlowState& s = flow.state();
  const auto dynamic_on = [&](XzScheme scheme, EddyViscosity& sgs) {
    FftPoissonSolver pressure(g, MPI_COMM_WORLD, scheme);
    XzTerms xz(g, scheme, pressure, MPI_COMM_WORLD);
    XzStrain strain(g);
    xz.transform_velocity(s);
    xz.strain_derivatives(strain);
    sgs.update(s, p.nu(), 1.0, MPI_COMM_WORLD, &strain);
  };
  EddyViscosity stencil(g, p.eddy_viscosity), fd2(g, p.eddy_viscosity);
  stencil.update(s, p.nu(), 1.0, MPI_COMM_WORLD);
  dynamic_on(XzScheme::Fd2, fd2);
  EXPECT_LT(max_difference(g, stencil.nu_t(), fd2.nu_t()), 1e-12 * max_abs(g, stencil.nu_t()));
  for (int j = 0; j < g.ny; ++j)
    EXPECT_NEAR(fd2.dynamic_coefficient()[j], stencil.dynamic_coefficient()[j], 1e-12);

  EddyViscosity spectral(g, p.eddy_viscosity);
  dynamic_on(XzScheme::Spectral, spectral);
  const std::vector<double> c1 = spectral.dynamic_coefficient();
  const Field3 nu1 = spectral.nu_t();
  // ... and it is the spectral strain it read, not the stencils'.
  EXPECT_GT(max_difference(g, nu1, stencil.nu_t()), 0.01 * max_abs(g, stencil.nu_t()));
  for (Field3* f : {&s.u, &s.v, &s.w})
    for (std::size_t q = 0; q < f->size(); ++q)
      f->data()[q] *= 3.0;
  dynamic_on(XzScheme::Spectral, spectral);
  double core = 0.0, worst_c = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    worst_c = std::max(worst_c, std::abs(spectral.dynamic_coefficient()[j] - c1[j]));
    if (std::abs(g.yc(j) - 1.0) < 0.5) core = std::max(core, c1[j]);
  }
  Field3 tripled = nu1;
  for (std::size_t q = 0; q < tripled.size(); ++q)
    tripled.data()[q] *= 3.0;
  EXPECT_LT(worst_c, 1e-12);
  EXPECT_LT(max_difference(g, spectral.nu_t(), tripled), 1e-10 * max_abs(g, tripled));
  EXPECT_GT(core, 1e-3);
  EXPECT_LT(core, 0.1);
}

// Independent paths to the same numbers: the fd2 stencils of momentum_terms,
// eddy_viscosity and projection against the Fourier-space path with fd2's
// multipliers, on a random field with the Smagorinsky model on.
TEST(XzScheme, Fd2MultipliersReproduceTheStencils) {
  const ChannelGrid g = small_grid(12, 10, 8);
  FlowState s(g);
  random_velocity(g, s, WallCondition::NoSlip);
  const double nu = 0.01;
  SgsParams sp;
  sp.cs = 0.17;
  EddyViscosity sgs_stencil(g, sp), sgs_fourier(g, sp);
  sgs_stencil.update(s, nu, 1.0, MPI_COMM_WORLD);
  FftPoissonSolver pressure(g, MPI_COMM_WORLD, XzScheme::Fd2);
  XzTerms xz(g, XzScheme::Fd2, pressure, MPI_COMM_WORLD);
  XzStrain strain(g);
  xz.transform_velocity(s);
  xz.strain_derivatives(strain);
  sgs_fourier.update(s, nu, 1.0, MPI_COMM_WORLD, &strain);
  EXPECT_LT(max_difference(g, sgs_stencil.nu_t(), sgs_fourier.nu_t()),
            1e-13 * max_abs(g, sgs_stencil.nu_t()));

  MomentumRhs stencil(g), fourier(g);
  convection_and_diffusion(g, s, nu, true, stencil, &sgs_stencil);
  xz.convection_and_diffusion(s, nu, true, &sgs_fourier, &strain, fourier);
  const double scale = max_abs(g, stencil.u);
  EXPECT_LT(max_difference(g, stencil.u, fourier.u), 1e-13 * scale);
  EXPECT_LT(max_difference(g, stencil.v, fourier.v), 1e-13 * scale);
  EXPECT_LT(max_difference(g, stencil.w, fourier.w), 1e-13 * scale);

  // The projection: D, the Poisson solve and G against the Fourier-space one.
  FlowState s2 = s;
  const double dt = 0.1;
  Field3 rhs(g.nx, g.ny, g.nz_local), phi(g.nx, g.ny, g.nz_local);
  divergence(g, s, 1.0 / dt, rhs);
  pressure.solve(rhs, phi);
  exchange_halo(phi, MPI_COMM_WORLD);
  subtract_gradient(g, phi, dt, s);
  xz.project(dt, s2);
  EXPECT_LT(max_difference(g, s.u, s2.u), 1e-13);
  EXPECT_LT(max_difference(g, s.v, s2.v), 1e-13);
  EXPECT_LT(max_difference(g, s.w, s2.w), 1e-13);
  EXPECT_LT(max_difference(g, phi, s2.p), 1e-13 * max_abs(g, phi));
}

namespace {

// x-z momentum terms of a y-independent field (v = 0, free-slip walls, so
// every y term vanishes) against the exact -d(u_i u_j)/dx_j + nu lap u_i.
struct XzErrors {
  double u, w;
};
XzErrors xz_term_errors(XzScheme scheme, int n) {
  const ChannelGrid g = small_grid(n, 4, n, 2.0 * M_PI, 0.0);
  // Box 2 h x 2 pi h in x, z: wavenumbers pi and 1.
  const double kx = M_PI;
  auto u_at = [&](double x, double z) {
    return std::sin(kx * x) * std::cos(z) + 0.5 * std::cos(2 * kx * x);
  };
  auto w_at = [&](double x, double z) {
    return std::cos(kx * x) * std::sin(2 * z) + 0.3 * std::sin(z);
  };
  FlowState s(g);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        s.u(i, j, k) = u_at(g.x_face(i), g.z_centre(k));
        s.w(i, j, k) = w_at(g.x_centre(i), g.z_face(k));
      }
  apply_boundary_conditions(s, WallCondition::FreeSlip, WallCondition::FreeSlip, MPI_COMM_WORLD);
  const double nu = 0.05;
  MomentumRhs out(g);
  if (scheme == XzScheme::Fd2) {
    convection_and_diffusion(g, s, nu, true, out);
  } else {
    FftPoissonSolver pressure(g, MPI_COMM_WORLD, scheme);
    XzTerms xz(g, scheme, pressure, MPI_COMM_WORLD);
    xz.transform_velocity(s);
    xz.convection_and_diffusion(s, nu, true, nullptr, nullptr, out);
  }
  // Exact terms by central differences of the closed forms at step 1e-4 (error ~1e-8 relative)
  // would limit the check; the derivatives are written out instead.
  auto du_dx = [&](double x, double z) {
    return kx * std::cos(kx * x) * std::cos(z) - kx * std::sin(2 * kx * x);
  };
  auto du_dz = [&](double x, double z) { return -std::sin(kx * x) * std::sin(z); };
  auto lap_u = [&](double x, double z) {
    return -(kx * kx + 1.0) * std::sin(kx * x) * std::cos(z) - 2.0 * kx * kx * std::cos(2 * kx * x);
  };
  auto dw_dx = [&](double x, double z) { return -kx * std::sin(kx * x) * std::sin(2 * z); };
  auto dw_dz = [&](double x, double z) {
    return 2.0 * std::cos(kx * x) * std::cos(2 * z) + 0.3 * std::cos(z);
  };
  auto lap_w = [&](double x, double z) {
    return -(kx * kx + 4.0) * std::cos(kx * x) * std::sin(2 * z) - 0.3 * std::sin(z);
  };
  // -d(uu)/dx - d(uw)/dz = -2 u u_x - u_z w - u w_z
  auto rhs_u = [&](double x, double, double z) {
    const double u = u_at(x, z), w = w_at(x, z);
    return -2.0 * u * du_dx(x, z) - du_dz(x, z) * w - u * dw_dz(x, z) + nu * lap_u(x, z);
  };
  auto rhs_w = [&](double x, double, double z) {
    const double u = u_at(x, z), w = w_at(x, z);
    return -du_dx(x, z) * w - u * dw_dx(x, z) - 2.0 * w * dw_dz(x, z) + nu * lap_w(x, z);
  };
  return {test::max_error(g, out.u, test::At::UFace, rhs_u),
          test::max_error(g, out.w, test::At::WFace, rhs_w)};
}

} // namespace

TEST(XzScheme, MomentumTermsConvergeAtEachSchemesOrder) {
  const XzErrors f16 = xz_term_errors(XzScheme::Fd2, 16), f32 = xz_term_errors(XzScheme::Fd2, 32);
  const XzErrors c16 = xz_term_errors(XzScheme::Compact6, 16),
                 c32 = xz_term_errors(XzScheme::Compact6, 32);
  const XzErrors s16 = xz_term_errors(XzScheme::Spectral, 16),
                 s32 = xz_term_errors(XzScheme::Spectral, 32);
  if (Comm().is_root())
    std::printf(
        "[ xz terms ] max error u, w at n = 16 / 32: fd2 %.2e %.2e / %.2e %.2e (order %.2f), "
        "compact6 %.2e %.2e / %.2e %.2e (order %.2f), spectral %.1e %.1e / %.1e %.1e\n",
        f16.u, f16.w, f32.u, f32.w, test::observed_order(f16.u, f32.u), c16.u, c16.w, c32.u, c32.w,
        test::observed_order(c16.u, c32.u), s16.u, s16.w, s32.u, s32.w);
  EXPECT_NEAR(test::observed_order(f16.u, f32.u), 2.0, 0.15);
  EXPECT_NEAR(test::observed_order(f16.w, f32.w), 2.0, 0.15);
  EXPECT_NEAR(test::observed_order(c16.u, c32.u), 6.0, 0.4);
  EXPECT_NEAR(test::observed_order(c16.w, c32.w), 6.0, 0.4);
  // Products of modes up to 2 x 2: resolved on 16 points, so round-off.
  EXPECT_LT(std::max({s16.u, s16.w, s32.u, s32.w}), 1e-11);
}

namespace {
// sum over the grid of u_i N_i(u) dV for the convection N alone (nu = 0) of a
// random field projected with the scheme (divergence-free, and dealiased for
// spectral), against the sum of |u_i N_i| dV.
double convection_energy_budget(XzScheme scheme) {
  const ChannelGrid g = small_grid(16, 12, 16);
  FlowState s(g);
  random_velocity(g, s, WallCondition::FreeSlip);
  FftPoissonSolver pressure(g, MPI_COMM_WORLD, scheme);
  XzTerms xz(g, scheme, pressure, MPI_COMM_WORLD);
  xz.project(1.0, s);
  apply_boundary_conditions(s, WallCondition::FreeSlip, WallCondition::FreeSlip, MPI_COMM_WORLD);
  EXPECT_LT(xz.max_divergence(s), 1e-11);
  MomentumRhs n(g);
  xz.transform_velocity(s);
  xz.convection_and_diffusion(s, 0.0, false, nullptr, nullptr, n);
  double sum = 0.0, size = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double pu = s.u(i, j, k) * n.u(i, j, k) * g.dyc(j);
        const double pw = s.w(i, j, k) * n.w(i, j, k) * g.dyc(j);
        const double pv = j > 0 ? s.v(i, j, k) * n.v(i, j, k) * g.dyf(j) : 0.0;
        sum += pu + pv + pw;
        size += std::abs(pu) + std::abs(pv) + std::abs(pw);
      }
  return Comm().sum(sum) / Comm().sum(size);
}
} // namespace

TEST(XzScheme, SpectralConvectionConservesKineticEnergyToRoundOff) {
  const double spectral = convection_energy_budget(XzScheme::Spectral);
  const double fd2 = convection_energy_budget(XzScheme::Fd2);
  const double compact6 = convection_energy_budget(XzScheme::Compact6);
  if (Comm().is_root())
    std::printf("[ energy ] convection's sum u.N dV / sum |u.N| dV: spectral %.1e, fd2 %.1e, "
                "compact6 %.1e\n",
                spectral, fd2, compact6);
  EXPECT_LT(std::abs(spectral), 1e-13);
  EXPECT_LT(std::abs(fd2), 1e-13);
  // Compact6 in divergence form without dealiasing is not conservative: aliasing moves
  // energy. It is measured here (and in the time test) so a change of form shows.
  EXPECT_GT(std::abs(compact6), 1e-10);
}
