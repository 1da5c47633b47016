#pragma once
// Initial velocity fields. "turbulent": Reichardt's mean profile plus near-wall
// streaks (spanwise wavelength ~100 wall units), a streamwise modulation and
// random noise, made divergence-free by one projection. "laminar": the
// Poiseuille parabola for the driving. "rest": zero. Noise is a hash of the
// global cell index, so the field does not depend on the rank count.
#include <cstdint>
#include <string>

#include "flow/channel_flow.hpp"

namespace salto {

struct InitialCondition {
  std::string type = "turbulent";
  double amplitude = 0.15;
  std::uint64_t seed = 12345;
};

void set_initial_condition(ChannelFlow& flow, const InitialCondition& ic);

// Reichardt (1951) law of the wall, U+ as a function of y+.
double reichardt_u_plus(double y_plus);

} // namespace salto
