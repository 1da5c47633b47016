// Particle forces and integration: the drag law, terminal settling, a stiff
// grain, the Basset history against full quadrature and an analytic
// Stokes-regime solution, rotational drag in the Stokes limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mpi_comm.hpp"
#include "coupling/analytic_samplers.hpp"
#include "flow/initial_condition.hpp"
#include "order_check.hpp"
#include "particles/basset_history.hpp"
#include "particles/drag.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/particle_system.hpp"
#include "particles/rotational_drag.hpp"

using namespace salto;

TEST(Drag, YenValues) {
  // Reference values: CalebBell/fluids docstring (Re = 200) and physics-reference.md.
  EXPECT_NEAR(yen_drag_coefficient(200.0), 0.7822647002187014, 1e-13);
  EXPECT_NEAR(yen_drag_coefficient(1.0), 28.00798, 1e-5);
  EXPECT_NEAR(yen_drag_coefficient(20.0), 2.41289, 1e-5);
  EXPECT_NEAR(yen_drag_coefficient(100.0), 1.00779, 1e-5);
  // drag_factor = (3/4) C_D |u_r|.
  EXPECT_NEAR(drag_factor(2.0, 50.0), 0.75 * yen_drag_coefficient(100.0) * 2.0, 1e-12);
}

TEST(RotationalDrag, StokesLimit) {
  // Re_r < 1: C_t = 16 pi / Re_r, so C_t |w| = 64 pi / Re*.
  const double re_star = 20.0, spin = 0.01;
  EXPECT_NEAR(rotational_drag_coefficient(re_star * spin / 4) * spin, 64 * M_PI / re_star, 1e-12);
  EXPECT_NEAR(spin_relaxation_rate(spin, re_star, 2.65),
              15.0 / (16 * M_PI * 2.65) * 64 * M_PI / re_star, 1e-12);
  // The table is nearly continuous at its range boundaries (physics-reference.md 2.4).
  for (double re : {1.0, 10.0, 20.0, 50.0})
    EXPECT_NEAR(rotational_drag_coefficient(re * (1 - 1e-9)) / rotational_drag_coefficient(re), 1.0,
                0.01);
}

namespace {
ParticleRunSetup quiescent_setup(double rp, double tau_star, std::vector<std::string> forces) {
  ParticleRunSetup s;
  s.params.rp = rp;
  s.params.tau_star = tau_star;
  s.params.forces = ForceSet::from_names(forces);
  s.params.spin = false;
  s.lx = s.lz = 1000.0;
  return s;
}

} // namespace

TEST(Settling, TerminalVelocityFromTheDragLaw) {
  const QuiescentSampler still;
  // C_D from the slip, and held at its settling value (particles.drag_reynolds
  // = "settling"): both must fall at the speed where drag balances weight.
  for (const bool held : {false, true}) {
    ParticleRunSetup s = quiescent_setup(73.0, 0.0573, {"weight", "drag", "added_mass"});
    s.dt = 0.01;
    const double expected = settling_speed(s.params.re_star(), s.params.tau_star);
    if (held) s.params.drag_cd_speed = expected;
    ParticleSystem sys(s, still, MPI_COMM_WORLD);
    sys.add_particle(0, Vec3(1.0, 1e6, 1.0), Vec3::Zero());
    for (int n = 0; n < 20000; ++n)
      sys.step(); // 200 d/u*: many response times
    if (sys.store().size() == 1) {
      const double got = -sys.store().v[0];
      std::printf("[ settling ] C_D %s: w_s = %.12f u*, drag law %.12f (rel. %.1e)\n",
                  held ? "held" : "from the slip", got, expected,
                  std::abs(got - expected) / expected);
      EXPECT_NEAR(got / expected, 1.0, 1e-6);
    }
  }
}

TEST(Settling, StiffGrainStaysBoundedAndRelaxes) {
  // Re* = 1e-4: response time (4/3)(s + C_m) Re*/24 ~ 2e-5, a thousandth of dt = 0.02.
  const double rp = 1e-4 / std::sqrt(0.05);
  ParticleRunSetup s = quiescent_setup(rp, 0.05, {"weight", "drag", "added_mass"});
  s.dt = 0.02;
  const double tau_p = 4.0 / 3.0 * s.params.inertia() * s.params.re_star() / 24.0;
  ASSERT_LT(tau_p, 1.1e-3 * s.dt);
  // In a sheared log-law flow the grain must follow the fluid and sink at w_s.
  const LogLawSampler flow(s.params.re_star(), 0.25);
  ParticleSystem sys(s, flow, MPI_COMM_WORLD);
  sys.add_particle(0, Vec3(1.0, 1e4, 1.0), Vec3(50.0, 30.0, -20.0)); // far from equilibrium
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    sys.step();
    if (sys.store().size() == 1) worst = std::max(worst, sys.store().velocity(0).norm());
  }
  if (sys.store().size() == 1) {
    const double ws = settling_speed(s.params.re_star(), s.params.tau_star);
    const Vec3 u = sys.store().velocity(0);
    const double uf = flow.velocity(sys.store().y[0]);
    std::printf("[ stiff ] tau_p/dt = %.1e; u = (%.9f, %.9f, %.3g) vs fluid %.9f, -w_s = %.9f\n",
                tau_p / s.dt, u.x(), u.y(), u.z(), uf, -ws);
    EXPECT_LT(worst, 60.0 * 1.01);
    EXPECT_NEAR(u.x() / uf, 1.0, 1e-6);
    EXPECT_NEAR(-u.y() / ws, 1.0, 1e-6);
    EXPECT_NEAR(u.z(), 0.0, 1e-9);
  }
}

TEST(Basset, WindowTailMatchesFullQuadrature) {
  const double h = 0.01;
  BassetHistory fast(BassetMethod::WindowTail, 32, h, true);
  BassetHistory full(BassetMethod::Full, 32, h, true);
  fast.resize(1);
  full.resize(1);
  const Vec3 w0(0.3, -0.2, 0.1);
  fast.reset(0, w0);
  full.reset(0, w0);
  double worst = 0.0, scale = 0.0;
  for (int n = 1; n <= 3000; ++n) { // t/t_win up to 94
    const double t = n * h;
    const Vec3 w = w0 + Vec3(std::sin(t), std::cos(2 * t) - 1, 0.5 * std::sin(0.3 * t));
    fast.push(0, w);
    full.push(0, w);
    worst = std::max(worst, (fast.integral(0) - full.integral(0)).norm());
    scale = std::max(scale, full.integral(0).norm());
  }
  std::printf("[ basset ] window 32 + tail vs full: max |diff| / max |B| = %.2e\n", worst / scale);
  EXPECT_LT(worst / scale, 5e-3); // the kernel-fit floor of the m = 10 set (< 1 % to t/t_win = 100)
}

// The history pass takes grains four at a time, every lag of the window
// whatever a grain's age: each grain's mean is the one it has alone, bit for
// bit, and a young history (or one restarted over a full ring) reads nothing
// of the ring's older steps: it equals the Full method's sum to rounding.
TEST(Basset, MeansOfManyGrainsAreEachGrainsOwn) {
  const double h = 0.02;
  const int window = 8;
  constexpr std::size_t kGrains = 7; // a block of four and three alone
  BassetHistory fast(BassetMethod::WindowTail, window, h, true);
  BassetHistory full(BassetMethod::Full, window, h, true);
  fast.resize(kGrains);
  full.resize(kGrains);
  auto slip = [](std::size_t p, int n) {
    const double t = 0.37 * n + static_cast<double>(p);
    return Vec3(std::sin(t), std::cos(1.3 * t), 0.2 * std::sin(0.7 * t));
  };
  for (std::size_t p = 0; p < kGrains; ++p) {
    const int steps = 3 * static_cast<int>(p); // 0 .. 18: young and full windows
    for (auto* b : {&fast, &full})
      b->reset(p, slip(p, 0));
    for (int n = 1; n <= steps; ++n)
      for (auto* b : {&fast, &full})
        b->push(p, slip(p, n));
  }
  // Two grains restart over a full ring, one with a partial first step.
  for (const std::size_t p : {std::size_t{5}, std::size_t{6}}) {
    for (auto* b : {&fast, &full})
      b->reset(p, slip(p, 40), p == 5 ? 0.4 : 1.0);
    for (int n = 1; n <= 3; ++n)
      for (auto* b : {&fast, &full})
        b->push(p, slip(p, 40 + n));
  }
  std::vector<Vec3> means(kGrains);
  fast.step_means(kGrains, means.data());
  for (std::size_t p = 0; p < kGrains; ++p) {
    const Vec3 alone = fast.step_mean(p);
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(means[p][c], alone[c]) << "grain " << p << ", component " << c;
    // Within the window (every grain but 3 and 4, whose older steps went to
    // the tail's fit) the window's sum is the Full sum in another order.
    if (p == 3 || p == 4) continue;
    const Vec3 reference = full.step_mean(p);
    EXPECT_LT((alone - reference).norm(), 1e-12 * (1.0 + reference.norm())) << "grain " << p;
  }
}

TEST(Basset, QuadratureOrderOnAnExactIntegral) {
  // w = t^2: B(t) = int 2 tau (t - tau)^(-1/2) dtau = (8/3) t^(3/2).
  auto error = [](double h) {
    BassetHistory full(BassetMethod::Full, 8, h, false);
    full.resize(1);
    full.reset(0, Vec3::Zero());
    const int n = static_cast<int>(std::lround(1.0 / h));
    for (int k = 1; k <= n; ++k)
      full.push(0, Vec3(k * h * k * h, 0, 0));
    return std::abs(full.integral(0).x() - 8.0 / 3.0);
  };
  const double e1 = error(0.01), e2 = error(0.005), e3 = error(0.0025);
  const double order = std::log(e2 / e3) / std::log(2.0);
  std::printf("[ basset ] piecewise-constant g: errors %.3e %.3e %.3e, order %.2f\n", e1, e2, e3,
              order);
  EXPECT_TRUE(test::order_within(
      order, 1.5)); // a piecewise-constant g against the t^(-1/2) kernel: h^(3/2)
  EXPECT_LT(e3, 2e-3);
}

TEST(Basset, QuadratureOrderAfterAPartialFirstStep) {
  // An impact restarts the history inside a step: the first step after it is
  // phi h long. The slip jumps to w0 at t0, then w = w0 + (t - t0)^2, pushed at
  // t0 + phi h, t0 + (phi + 1) h, ...: B = (8/3) tau^(3/2) at t_n (tau = t_n - t0)
  // plus the initial-slip term w0 / sqrt(t - t0), which integral() gives as
  // its mean over the coming step. Taken as a whole step, the first entry's
  // weight and the time since t0 would be off by (1 - phi) h: first order.
  const double phi = 0.3, w0 = 1.0, tau_end = 0.25;
  auto error = [&](double h, bool phase_known) {
    BassetHistory full(BassetMethod::Full, 8, h, true);
    full.resize(1);
    full.reset(0, Vec3(w0, 0, 0), phase_known ? phi : 1.0);
    const int n = static_cast<int>(std::lround(tau_end / h));
    double tau = 0.0;
    for (int k = 0; k < n; ++k) {
      tau = (phi + k) * h;
      full.push(0, Vec3(w0 + tau * tau, 0, 0));
    }
    const double exact =
        (8.0 / 3.0) * tau * std::sqrt(tau) + w0 * 2.0 * (std::sqrt(tau + h) - std::sqrt(tau)) / h;
    return std::abs(full.integral(0).x() - exact) / exact;
  };
  const double e1 = error(0.01, true), e2 = error(0.005, true), e3 = error(0.0025, true);
  const double order = std::log(e2 / e3) / std::log(2.0), whole = error(0.0025, false);
  std::printf("[ basset ] first step %.1f h: relative errors %.3e %.3e %.3e, order %.2f; taken "
              "as a whole step %.3e at h = 0.0025\n",
              phi, e1, e2, e3, order, whole);
  EXPECT_TRUE(test::order_within(order, 1.5));
  EXPECT_GT(whole, 10.0 * e3);
}

namespace {
// v(t) of m dv/dt = -G - K v - beta int v'(tau) / sqrt(pi (t - tau)) dtau... written
// with the Basset coefficient c: m dv/dt = -G - K v - c int v'/sqrt(t - tau), v(0) = 0.
// Laplace: V = -G / (s (m s + c sqrt(pi) sqrt(s) + K)); with a, b the roots of
// m p^2 + c sqrt(pi) p + K, and L^-1[1/(s (sqrt(s) - a))] = (exp(a^2 t) erfc(-a sqrt t) - 1)/a.
double stokes_basset_velocity(double t, double m, double g, double k, double c) {
  const double beta = c * std::sqrt(M_PI);
  const double disc = std::sqrt(beta * beta - 4 * m * k);
  const double a = (-beta + disc) / (2 * m), b = (-beta - disc) / (2 * m);
  auto f = [t](double r) { return (std::exp(r * r * t) * std::erfc(-r * std::sqrt(t)) - 1) / r; };
  return -(g / m) * (f(a) - f(b)) / (a - b);
}
} // namespace

TEST(Basset, StokesSettlingFromRestMatchesTheAnalyticSolution) {
  // Light grain (s = 1.1, no added mass) so the characteristic roots are real;
  // Re* = 1e-5 and a terminal speed of 1e-3 u* keep Re_p ~ 1e-8, where Yen's law
  // is Stokes' to 0.15 sqrt(Re_p) ~ 2e-5. Times scale with Re*.
  const QuiescentSampler still;
  const double re = 1e-5, tau_star = re / 0.018, scale = re / 1e-3;
  auto run = [&](double dt, BassetMethod method, double& analytic) {
    ParticleRunSetup s =
        quiescent_setup(re / std::sqrt(tau_star), tau_star, {"weight", "drag", "basset"});
    s.params.r = 0.1;
    s.params.basset_window = 32;
    s.basset_method = method;
    s.dt = dt;
    ParticleSystem sys(s, still, MPI_COMM_WORLD);
    sys.add_particle(0, Vec3(1.0, 1e6, 1.0), Vec3::Zero());
    const double t_end = 2e-3 * scale;
    const int n = static_cast<int>(std::lround(t_end / dt));
    for (int k = 0; k < n; ++k)
      sys.step();
    analytic = stokes_basset_velocity(t_end, s.params.inertia(), 1.0 / s.params.tau_star,
                                      18.0 / s.params.re_star(),
                                      9.0 / std::sqrt(M_PI * s.params.re_star()));
    return sys.store().size() == 1 ? sys.store().v[0] : 0.0;
  };
  double exact = 0.0;
  // Full quadrature: the time discretisation alone.
  const double v1 = run(8e-6 * scale, BassetMethod::Full, exact),
               v2 = run(4e-6 * scale, BassetMethod::Full, exact),
               v3 = run(2e-6 * scale, BassetMethod::Full, exact);
  // O(1) window + tail at the same steps: adds the kernel-fit error.
  const double vw = run(4e-6 * scale, BassetMethod::WindowTail, exact);
  if (Comm().is_root()) {
    const double e1 = std::abs(v1 - exact) / std::abs(exact),
                 e2 = std::abs(v2 - exact) / std::abs(exact),
                 e3 = std::abs(v3 - exact) / std::abs(exact),
                 ew = std::abs(vw - exact) / std::abs(exact);
    const double no_basset = -(1.0 / tau_star) / (18.0 / re); // terminal without history
    std::printf("[ basset stokes ] v(2e-3) exact %.6e; full quadrature rel. errors dt=h,h/2,h/4: "
                "%.2e %.2e %.2e (order %.2f); window+tail at h/2: %.2e; drag-only terminal %.3e\n",
                exact, e1, e2, e3, std::log(e1 / e3) / std::log(4.0), ew, no_basset);
    // Second order: the force is the history's mean over each step, its own
    // part implicit (held at its start value instead: 1.7e-4 at h, order 1.0).
    EXPECT_LT(e3, 1e-6);
    EXPECT_LT(ew, 1e-3);
    EXPECT_GT(std::log(e1 / e3) / std::log(4.0), 1.8);
    // The history force matters here: the velocity is well below the drag-only terminal one.
    EXPECT_GT(std::abs(exact - no_basset) / std::abs(no_basset), 0.05);
  }
}

TEST(WallLaw, HandValuesAtHopHeights) {
  // u/u* at 1 d and 2 d above the crests (origin 0.25 d below them) for the
  // 1.79 tau*c grains (Re* = 17.4713), by hand (Python, independent of salto):
  // y+ = (h + 0.25) Re*, ks+ = ks Re*.
  const double re = 17.4712655523;
  struct Row {
    double ks, h, nikuradse, colebrook, shifted;
  };
  const Row rows[] = {{1, 1, 9.904413, 8.254878, 10.313194},
                      {1, 2, 11.338039, 9.688504, 11.988251},
                      {2, 1, 7.783554, 6.767938, 10.028249},
                      {2, 2, 9.217180, 8.201564, 11.173529}};
  for (const Row& r : rows) {
    const double yp = (r.h + 0.25) * re, ksp = r.ks * re;
    EXPECT_NEAR(rough_wall_u_plus(yp, ksp, WallLaw::Nikuradse), r.nikuradse, 1e-6);
    EXPECT_NEAR(rough_wall_u_plus(yp, ksp, WallLaw::Colebrook), r.colebrook, 1e-6);
    EXPECT_NEAR(rough_wall_u_plus(yp, ksp, WallLaw::ReichardtShifted), r.shifted, 1e-6);
    const LogLawSampler flow(re, 0.25, {r.ks, WallLaw::Nikuradse});
    EXPECT_NEAR(flow.velocity(r.h), r.nikuradse, 1e-5); // tabulated
  }
  // Hand values of the roughness functions at ks+ = 17.4713 and 34.9425.
  EXPECT_NEAR(nikuradse_delta_b(re), 2.816810, 1e-6);
  EXPECT_NEAR(nikuradse_delta_b(2 * re), 4.937668, 1e-6);
  EXPECT_NEAR(colebrook_delta_u(re), 4.466345, 1e-6);
  // Fully rough: Nikuradse's (1/kappa) ln(y/ks) + 8.5; hydraulically smooth: no shift.
  EXPECT_NEAR(rough_wall_u_plus(3000.0, 300.0, WallLaw::Nikuradse), std::log(10.0) / 0.41 + 8.5,
              1e-9);
  EXPECT_NEAR(rough_wall_u_plus(5.0, 1.0, WallLaw::Nikuradse), reichardt_u_plus(5.0), 1e-12);
}

TEST(Magnus, VectorAndThesisFormsByHand) {
  // u_f = (10, 0, 0), u_p = (7, 1, 0): u_r = (3, -1, 0); curl u = (0, 0, -4),
  // spin (0, 0, 1): omega_r = (0, 0, -3). omega_r x u_r = (-3, -9, 0).
  FluidSample f;
  f.u = Vec3(10.0, 0.0, 0.0);
  f.vorticity = Vec3(0.0, 0.0, -4.0);
  const Vec3 up(7.0, 1.0, 0.0), spin(0.0, 0.0, 1.0);
  const Vec3 vector = magnus_force(f, up, spin, MagnusForm::Vector);
  const Vec3 thesis = magnus_force(f, up, spin, MagnusForm::Thesis);
  EXPECT_NEAR((vector - Vec3(-2.25, -6.75, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((thesis - Vec3(0.0, -0.75 * std::sqrt(10.0) * 3.0, 0.0)).norm(), 0.0, 1e-14);
}
