#pragma once
// Drag: (3/4) C_D(Re_p) |u_r| u_r per unit particle volume (units rho u*^2/d),
// with Yen's (1992) drag law for a sphere,
//   C_D = 24/Re (1 + 0.15 sqrt(Re) + 0.017 Re) - 0.208 / (1 + 1e4 / sqrt(Re)),
// valid to Re = 2e5 (as coded in CalebBell/fluids, `Yen`).
#include <cmath>

namespace salto {

inline double yen_drag_coefficient(double re) {
  return 24.0 / re * (1.0 + 0.15 * std::sqrt(re) + 0.017 * re) -
         0.208 / (1.0 + 1e4 / std::sqrt(re));
}

// K = (3/4) C_D |u_r|, the factor that multiplies u_r; finite as |u_r| -> 0
// (C_D |u_r| -> 24 / Re*).
inline double drag_factor(double slip_speed, double re_star) {
  const double re = re_star * slip_speed;
  const double sr = std::sqrt(re);
  const double cd_times_speed =
      24.0 / re_star * (1.0 + 0.15 * sr + 0.017 * re) - 0.208 * slip_speed / (1.0 + 1e4 / sr);
  // Both sides computed, then chosen (the Stokes limit near rest): straight
  // lines that a loop over grains runs as vector instructions. At rest
  // 1e4 / sr is inf and the quotient 0, harmless.
  return re < 1e-8 ? 0.75 * 24.0 / re_star : 0.75 * cd_times_speed;
}

// K with C_D held at its value for the relative speed cd_speed (u*): the
// drag's Reynolds number read from the settling velocity instead of the slip.
inline double drag_factor_held(double slip_speed, double re_star, double cd_speed) {
  return 0.75 * yen_drag_coefficient(re_star * cd_speed) * slip_speed;
}

// Terminal settling speed in still fluid, in u*: the drag (3/4) C_D w^2 equals
// the submerged weight per unit volume, 1/tau* in units of rho u*^2/d.
inline double settling_speed(double re_star, double tau_star) {
  double lo = 1e-9, hi = 1e4;
  for (int i = 0; i < 200; ++i) {
    const double w = std::sqrt(lo * hi);
    (0.75 * yen_drag_coefficient(re_star * w) * w * w < 1.0 / tau_star ? lo : hi) = w;
  }
  return std::sqrt(lo * hi);
}

} // namespace salto
