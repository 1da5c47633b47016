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
};

// Mean law of the wall over a bed of grains of size d: Reichardt's smooth-wall
// profile shifted down by the Cebeci-Bradshaw fit of Nikuradse's roughness
// function Delta B(ks+) with ks = d. The shift is blended in as
// Delta B (1 - exp(-y+/ks+)) so the profile stays continuous from the wall.
// y+ = (y + y0) Re*, the virtual origin y0 below the grain crests.
class LogLawSampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  LogLawSampler(double re_star, double virtual_origin);
  [[nodiscard]] FluidSample sample(const Vec3& x, double t,
                                   const SampleNeeds& needs) const override;
  [[nodiscard]] const char* name() const override { return "loglaw"; }
  [[nodiscard]] double velocity(double y) const; // u/u* at height y (d) above the crests
  [[nodiscard]] double shear(double y) const;    // du/dy in u*/d

private:
  [[nodiscard]] double analytic_velocity(double y) const;
  double re_star_, y0_, delta_b_;
  // u and du/dy tabulated near the bed, where grains sample it, for speed.
  static constexpr double kTableTop = 40.0, kTableStep = 1e-3;
  std::vector<double> u_table_, shear_table_;
};

double roughness_function_delta_b(double ks_plus);

} // namespace salto
