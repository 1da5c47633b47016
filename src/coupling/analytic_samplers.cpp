#include "coupling/analytic_samplers.hpp"

#include <cmath>

#include "flow/initial_condition.hpp"

namespace salto {

namespace {
constexpr double kKappa = 0.41, kB = 5.2;
}

double nikuradse_delta_b(double ks_plus) {
  if (ks_plus < 2.25) return 0.0;
  const double full = kB - 8.5 + std::log(ks_plus) / kKappa;
  if (ks_plus >= 90.0) return full;
  return full * std::sin(0.4258 * (std::log(ks_plus) - 0.811));
}

double colebrook_delta_u(double ks_plus) {
  return std::log1p(0.3 * ks_plus) / kKappa;
}

double rough_wall_u_plus(double y_plus, double ks_plus, WallLaw law) {
  if (y_plus <= 0.0) return 0.0;
  const double smooth = reichardt_u_plus(y_plus);
  if (law == WallLaw::ReichardtShifted)
    return std::max(0.0, smooth - nikuradse_delta_b(ks_plus) *
                                      (ks_plus > 0.0 ? 1.0 - std::exp(-y_plus / ks_plus) : 0.0));
  const double shift =
      law == WallLaw::Nikuradse ? nikuradse_delta_b(ks_plus) : colebrook_delta_u(ks_plus);
  const double rough_log = std::log(y_plus) / kKappa + kB - shift;
  return std::max(0.0, std::min(smooth, rough_log));
}

LogLawSampler::LogLawSampler(double re_star, double virtual_origin, BedRoughness roughness)
    : re_star_(re_star), y0_(virtual_origin), roughness_(roughness) {
  const auto n = static_cast<std::size_t>((kTableTop + y0_) / kTableStep) + 2;
  u_table_.resize(n);
  shear_table_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    u_table_[i] = analytic_velocity(-y0_ + static_cast<double>(i) * kTableStep);
  for (std::size_t i = 0; i + 1 < n; ++i)
    shear_table_[i] = (u_table_[i + 1] - u_table_[i]) / kTableStep;
  shear_table_[n - 1] = shear_table_[n - 2];
}

double LogLawSampler::velocity(double y) const {
  const double s = (y + y0_) / kTableStep;
  if (s <= 0.0) return 0.0;
  const auto i = static_cast<std::size_t>(s);
  if (i + 1 >= u_table_.size()) return analytic_velocity(y);
  const double f = s - static_cast<double>(i);
  return u_table_[i] + f * (u_table_[i + 1] - u_table_[i]);
}

double LogLawSampler::analytic_velocity(double y) const {
  return rough_wall_u_plus((y + y0_) * re_star_, roughness_.ks * re_star_, roughness_.law);
}

double LogLawSampler::shear(double y) const {
  const double s = (y + y0_) / kTableStep;
  if (s <= 0.0) return 0.0;
  const auto i = static_cast<std::size_t>(s);
  if (i + 1 >= u_table_.size()) {
    const double h = 1e-4;
    return (analytic_velocity(y + h) - analytic_velocity(y - h)) / (2.0 * h);
  }
  // Interpolated between cell slopes, so it is continuous.
  const double f = s - static_cast<double>(i);
  const std::size_t lo = i > 0 ? i - 1 : 0;
  const double a = 0.5 * (shear_table_[lo] + shear_table_[i]);
  const double b = 0.5 * (shear_table_[i] + shear_table_[i + 1]);
  return a + f * (b - a);
}

FluidSample LogLawSampler::sample(const Vec3& x, double, const SampleNeeds& needs) const {
  FluidSample s;
  s.u = Vec3(velocity(x.y()), 0.0, 0.0);
  if (needs.top_bottom) {
    s.u_top = Vec3(velocity(x.y() + 0.5), 0.0, 0.0);
    s.u_bottom = Vec3(velocity(x.y() - 0.5), 0.0, 0.0);
  }
  if (needs.vorticity) s.vorticity = Vec3(0.0, 0.0, -shear(x.y())); // omega_z = dv/dx - du/dy
  return s;
}

} // namespace salto
