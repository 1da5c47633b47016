// Linear stability as a check of the whole LES step: the least stable
// Orr-Sommerfeld mode of plane Poiseuille flow at Re = U_c h / nu = 10^4,
// alpha h = 1 (Orszag 1971: c = 0.23752649 + 0.00373967 i), first from the
// collocation solve itself, then grown by salto's step (convection, viscous
// terms, implicit wall-normal diffusion, projection, RK3) from a laminar
// channel at Re_tau = sqrt(2 10^4) with the mode added at a small amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "flow/initial_condition.hpp"
#include "flow_test_utils.hpp"
#include "orr_sommerfeld.hpp"

using namespace salto;

namespace {

const std::complex<double> kOrszag(0.23752649, 0.00373967);

// Slope of the least-squares line through (t, y).
double slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t q = 0; q < t.size(); ++q) {
    st += t[q];
    sy += y[q];
    stt += t[q] * t[q];
    sty += t[q] * y[q];
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

struct ModeInChannel {
  double growth_rate; // alpha Im(c), in U_c / h
  double phase_speed; // Re(c), in U_c
};

// The mode's amplitude in salto's channel, projected onto the eigenfunction
// every step over t U_c / h in [20, 100], fitted for its growth and travel.
ModeInChannel grow_mode(int nx, int ny, double first_cell_dy, double dt_over_h_uc,
                        XzScheme scheme = XzScheme::Fd2) {
  const Comm c;
  const double re_tau = std::sqrt(2.0e4), u_c = 0.5 * re_tau; // Re = u_c re_tau = 10^4
  GridSpec s = test::channel_spec(nx, ny, 2, 2.0 * std::numbers::pi, 0.5, 0.0); // 2-D mode
  s.stretching = stretching_for_first_cell(ny, first_cell_dy);
  const ChannelGrid g(s, c.rank(), c.size());
  FlowParams p;
  p.re_tau = re_tau;
  p.sgs = false;
  p.scheme = scheme;
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"laminar", 0.0, 1});
  const OrrSommerfeldMode mode(1.0e4, 1.0, 100);
  const double amplitude = 1e-5 * u_c;
  const std::complex<double> i(0.0, 1.0);
  FlowState& st = flow.state();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int q = 0; q < g.nx; ++q) {
        st.u(q, j, k) += amplitude * std::real(mode.u(g.yc(j) - 1.0) * std::exp(i * g.x_face(q)));
        if (j > 0)
          st.v(q, j, k) +=
              amplitude * std::real(mode.v(g.y_face[j] - 1.0) * std::exp(i * g.x_centre(q)));
      }
  flow.project();
  // The projection's weights: conj(v^) dy on the v faces, e^{-i x} on the columns.
  std::vector<std::complex<double>> weight_y(static_cast<std::size_t>(g.ny)), weight_x;
  for (int j = 1; j < g.ny; ++j)
    weight_y[static_cast<std::size_t>(j)] = std::conj(mode.v(g.y_face[j] - 1.0)) * g.dyf(j);
  for (int q = 0; q < g.nx; ++q)
    weight_x.push_back(std::exp(-i * g.x_centre(q)));
  std::vector<double> t, log_amplitude, phase;
  const double dt = dt_over_h_uc / u_c;
  const int steps = static_cast<int>(std::lround(100.0 / dt_over_h_uc));
  double unwrapped = 0.0, last = 0.0;
  for (int n = 1; n <= steps; ++n) {
    flow.step_with_dt(dt);
    std::complex<double> a = 0.0;
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 1; j < g.ny; ++j)
        for (int q = 0; q < g.nx; ++q)
          a += st.v(q, j, k) * weight_x[static_cast<std::size_t>(q)] *
               weight_y[static_cast<std::size_t>(j)];
    a = {c.sum(a.real()), c.sum(a.imag())};
    const double arg = std::arg(a);
    if (n > 1) unwrapped += std::remainder(arg - last, 2.0 * std::numbers::pi);
    last = arg;
    const double t_uc = n * dt_over_h_uc;
    if (t_uc < 20.0) continue;
    t.push_back(t_uc);
    log_amplitude.push_back(std::log(std::abs(a)));
    phase.push_back(unwrapped);
  }
  return {slope(t, log_amplitude), -slope(t, phase)}; // exp(i alpha (x - c t)), alpha = 1
}

} // namespace

TEST(OrrSommerfeldMode, LeastStableModeOfPoiseuilleIsOrszags) {
  const OrrSommerfeldMode mode(1.0e4, 1.0, 100);
  EXPECT_NEAR(mode.phase_speed().real(), kOrszag.real(), 1e-8);
  EXPECT_NEAR(mode.phase_speed().imag(), kOrszag.imag(), 1e-8);
  // Converged in n, and the clamped walls hold.
  const OrrSommerfeldMode finer(1.0e4, 1.0, 140);
  EXPECT_LT(std::abs(finer.phase_speed() - mode.phase_speed()), 1e-10);
  EXPECT_LT(std::abs(mode.v(1.0)) + std::abs(mode.v(-1.0)), 1e-14);
  EXPECT_LT(std::abs(mode.dv_dy(1.0)) + std::abs(mode.dv_dy(-1.0)), 1e-10);
}

// fd2 (x and z second order) on 32 x 256 cells, first cell 0.01 h, dt = 0.025 h/U_c
// (CFL 0.13). Measured: growth -0.74 %, c_r -0.75 % (2-core AMD EPYC VM, 1 and 2
// ranks alike). The growth error splits into about -1.5 % from space (ny 256 -> 384:
// -1.46 % -> -0.7 %, extrapolated to dt -> 0) and +0.7 % from time, which is
// first order in dt (dt 0.05 / 0.025 / 0.0125: -0.01 / -0.74 / -1.10 %): a splitting
// error of the step to be found (RK3 alone is third order, docs/verification.md).
// Every scheme on the same y grid and step (32 x 256 x 2 cells, first cell
// 0.01 h, dt 0.025 h/U_c, fitted over t U_c/h = 20-100).
class ChannelOrrSommerfeld : public ::testing::TestWithParam<XzScheme> {};

TEST_P(ChannelOrrSommerfeld, StepGrowsAndTravelsWithTheModeWithinOnePercent) {
  const ModeInChannel m = grow_mode(32, 256, 0.01, 0.025, GetParam());
  if (Comm().is_root())
    std::printf("Orr-Sommerfeld in the channel, %s: growth %.6e (%+.2f %%), c_r %.6f (%+.2f %%)\n",
                xz_scheme_name(GetParam()), m.growth_rate,
                100 * (m.growth_rate / kOrszag.imag() - 1), m.phase_speed,
                100 * (m.phase_speed / kOrszag.real() - 1));
  EXPECT_NEAR(m.growth_rate / kOrszag.imag(), 1.0, 0.01);
  EXPECT_NEAR(m.phase_speed / kOrszag.real(), 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Schemes, ChannelOrrSommerfeld,
                         ::testing::Values(XzScheme::Fd2, XzScheme::Spectral, XzScheme::Compact6),
                         [](const auto& scheme_info) {
                           return std::string(xz_scheme_name(scheme_info.param));
                         });
