#include "flow/initial_condition.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace salto {

namespace {
// splitmix64: a stateless hash giving uniform numbers from a counter.
double hash_uniform(std::uint64_t seed, std::uint64_t counter) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + counter + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 * 2.0 - 1.0; // in [-1, 1)
}
} // namespace

double reichardt_u_plus(double y_plus) {
  const double kappa = 0.41;
  return std::log(1.0 + kappa * y_plus) / kappa +
         7.8 * (1.0 - std::exp(-y_plus / 11.0) - y_plus / 11.0 * std::exp(-y_plus / 3.0));
}

namespace {

// The turbulent start: Reichardt's mean profile with near-wall streaks,
// channel-filling vortex pairs, oblique waves and hashed noise, projected.
void set_turbulent_field(ChannelFlow& flow, const InitialCondition& ic) {
  const ChannelGrid& g = flow.grid();
  FlowState& s = flow.state();
  const double re_tau = flow.params().re_tau;
  const bool both_walls = flow.params().top == WallCondition::NoSlip;
  auto wall_distance = [&](double y) { return both_walls ? std::min(y, 2.0 - y) : y; };
  const double u_centre = reichardt_u_plus(re_tau);
  // Near-wall streaks: spanwise wavelength near 100 wall units, >= 4 cells a wave.
  const int streaks =
      std::max(1, std::min(static_cast<int>(std::lround(g.lz * re_tau / 100.0)), g.nz / 4));
  const double beta_s = 2.0 * M_PI * streaks / g.lz;
  // Channel-filling streamwise vortex pairs and oblique waves at the largest
  // scales: these lift low-speed fluid and trigger the transition quickly.
  const double beta = 2.0 * M_PI * 2.0 / g.lz, alpha = 2.0 * M_PI / g.lx;
  const double a = ic.amplitude * u_centre;
  const double phase = 2.0 * M_PI * 0.5 * (1.0 + hash_uniform(ic.seed, ~0ULL));
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double y = g.yc(j), yw = wall_distance(y), yp = yw * re_tau;
        const double upper = (both_walls && y > 1.0) ? 1.0 : -1.0;
        const double streak_shape = (yp / 15.0) * std::exp(1.0 - yp / 15.0); // peak at y+ = 15
        const double bump = yw * (2.0 - yw);
        const std::uint64_t id = (static_cast<std::uint64_t>(g.k0 + k) * g.ny + j) * g.nx + i;
        const double xu = g.x_face(i), xc = g.x_centre(i);
        const double zc = g.z_centre(k), zw = g.z_face(k);
        const double yv = g.y_face[j];
        const double eta = both_walls ? yv - 1.0 : 0.5 * yv - 1.0; // in [-1, 1]
        const double gv = (1.0 - eta * eta) * (1.0 - eta * eta);   // v shape, zero slope at walls
        const double eta_c = both_walls ? y - 1.0 : 0.5 * y - 1.0;
        const double dgv = -4.0 * eta_c * (1.0 - eta_c * eta_c) * (both_walls ? 1.0 : 0.5);
        const double modulation_c = 1.0 + 0.5 * std::sin(alpha * xc + phase);
        s.u(i, j, k) =
            reichardt_u_plus(yp) +
            a * (streak_shape * std::sin(beta_s * zc + upper) * (1.0 + 0.5 * std::sin(alpha * xu)) +
                 0.5 * bump * std::cos(alpha * xu + beta * zc + phase) +
                 0.1 * bump * hash_uniform(ic.seed, 3 * id));
        // Vortex pairs: v = g(y) cos(beta z), w = -g'(y) sin(beta z) / beta (divergence-free).
        s.v(i, j, k) = j > 0 ? a * (0.5 * gv * std::cos(beta * zc) * modulation_c +
                                    0.05 * hash_uniform(ic.seed, 3 * id + 1) * gv)
                             : 0.0;
        s.w(i, j, k) = a * (-0.5 * dgv * std::sin(beta * zw) / beta * modulation_c +
                            0.5 * bump * std::sin(alpha * xc - beta * zw + phase) +
                            0.1 * bump * hash_uniform(ic.seed, 3 * id + 2));
      }
  flow.project();
}

} // namespace

void set_initial_condition(ChannelFlow& flow, const InitialCondition& ic) {
  const ChannelGrid& g = flow.grid();
  FlowState& s = flow.state();
  const double re_tau = flow.params().re_tau;
  const bool both_walls = flow.params().top == WallCondition::NoSlip;
  s.u.fill(0.0);
  s.v.fill(0.0);
  s.w.fill(0.0);
  s.p.fill(0.0);
  if (ic.type == "rest") {
    flow.apply_boundary_conditions();
    return;
  }
  if (ic.type == "laminar") {
    // nu u'' = -dP/dx with u = 0 on the no-slip walls.
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double y = g.yc(j);
          s.u(i, j, k) = both_walls ? 0.5 * re_tau * y * (2.0 - y) : 0.5 * re_tau * y * (4.0 - y);
        }
    flow.apply_boundary_conditions();
    return;
  }
  if (ic.type != "turbulent") throw InputError("flow.init.type: unknown '" + ic.type + "'");
  set_turbulent_field(flow, ic);
}

} // namespace salto
