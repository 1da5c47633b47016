#pragma once
// Analytic flows for particle runs without the LES.
#include <vector>

#include "particles/flow_sampler.hpp"

namespace salto {

// Still water.
class QuiescentSampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  [[nodiscard]] FluidSample sample(const Vec3&, double, const SampleNeeds&) const override {
    return {};
  }
  [[nodiscard]] const char* name() const override { return "quiescent"; }
  [[nodiscard]] bool steady_and_uniform() const override { return true; }
};

// Mean law of the wall over a bed of grains of size d (physics-reference.md
// 6b), u+ at y+ = (y + y0) Re*, the virtual origin y0 below the grain crests:
//   Nikuradse, Colebrook: u+ = min(Reichardt(y+), (1/kappa) ln y+ + B - Delta U(ks+)),
//     the rough log law in full where it lies below the smooth profile (from
//     the buffer layer up) and Reichardt's smooth profile below that; fully
//     rough it is Nikuradse's (1/kappa) ln(y/ks) + 8.5, smooth the smaller of
//     Reichardt's profile and the B = 5.2 log law;
//   ReichardtShifted: Reichardt(y+) - Delta B(ks+) (1 - exp(-y+/ks+)), the
//     first version, which applies only 53-83 % of the shift at hop heights.
// kappa = 0.41, B = 5.2.
double nikuradse_delta_b(double ks_plus); // Cebeci & Bradshaw's fit of Nikuradse's data
double colebrook_delta_u(double ks_plus); // (1/kappa) ln(1 + 0.3 ks+)
double rough_wall_u_plus(double y_plus, double ks_plus, WallLaw law);

class LogLawSampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  LogLawSampler(double re_star, double virtual_origin, BedRoughness roughness = {});
  [[nodiscard]] FluidSample sample(const Vec3& x, double t,
                                   const SampleNeeds& needs) const override;
  [[nodiscard]] const char* name() const override { return "loglaw"; }
  [[nodiscard]] bool steady_and_uniform() const override { return true; }
  [[nodiscard]] double velocity(double y) const; // u/u* at height y (d) above the crests
  [[nodiscard]] double shear(double y) const;    // du/dy in u*/d

private:
  [[nodiscard]] double analytic_velocity(double y) const;
  double re_star_, y0_;
  BedRoughness roughness_;
  // u and du/dy tabulated near the bed, where grains sample it, for speed.
  static constexpr double kTableTop = 40.0, kTableStep = 1e-3;
  std::vector<double> u_table_, shear_table_;
};

double roughness_function_delta_b(double ks_plus);

} // namespace salto
