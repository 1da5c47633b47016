#include "coupling/analytic_samplers.hpp"

#include <cmath>

#include "flow/initial_condition.hpp"

namespace salto {

double roughness_function_delta_b(double ks_plus) {
  constexpr double kappa = 0.41, b = 5.2;
  if (ks_plus < 2.25) return 0.0;
  const double full = b - 8.5 + std::log(ks_plus) / kappa;
  if (ks_plus >= 90.0) return full;
  return full * std::sin(0.4258 * (std::log(ks_plus) - 0.811));
}

LogLawSampler::LogLawSampler(double re_star, double virtual_origin)
    : re_star_(re_star), y0_(virtual_origin), delta_b_(roughness_function_delta_b(re_star)) {}

double LogLawSampler::velocity(double y) const {
  const double yp = (y + y0_) * re_star_;
  if (yp <= 0.0) return 0.0;
  const double u = reichardt_u_plus(yp) - delta_b_ * (1.0 - std::exp(-yp / re_star_));
  return std::max(u, 0.0);
}

double LogLawSampler::shear(double y) const {
  const double h = 1e-4;
  return (velocity(y + h) - velocity(std::max(y - h, -y0_))) / (y + h - std::max(y - h, -y0_));
}

FluidSample LogLawSampler::sample(const Vec3& x, double) const {
  FluidSample s;
  s.u = Vec3(velocity(x.y()), 0.0, 0.0);
  s.u_top = Vec3(velocity(x.y() + 0.5), 0.0, 0.0);
  s.u_bottom = Vec3(velocity(x.y() - 0.5), 0.0, 0.0);
  s.vorticity = Vec3(0.0, 0.0, -shear(x.y())); // omega_z = dv/dx - du/dy
  return s;
}

} // namespace salto
