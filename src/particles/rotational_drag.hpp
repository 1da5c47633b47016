#pragma once
// Spin relaxation by the rotational drag of a sphere (Yamamoto et al. 2001,
// table as coded in RocfluMacro's ppiclf_user_Torque.f):
//   d omega_p/dt = (15 / (16 pi s)) C_t(Re_r) |omega_r| omega_r,
//   C_t = C1/sqrt(Re_r) + C2/Re_r + C3 Re_r,  Re_r = Re* |omega_r| / 4,
// which reduces to the Stokes rotlet T = 8 pi mu a^3 omega_r for Re_r < 1.
#include <cmath>

namespace salto {

inline double rotational_drag_coefficient(double re_r) {
  // The table's rows by their upper bounds of Re_r (1, 10, 20, 50, the last
  // frozen beyond 100), chosen by comparisons, not a search: the loop over
  // grains runs it as vector instructions.
  const bool below10 = re_r < 10.0, below20 = re_r < 20.0, below50 = re_r < 50.0;
  const double c1 = below10 ? 0.0 : below20 ? 5.32 : below50 ? 6.44 : 6.45;
  const double c2 = below10 ? 16.0 * M_PI : below20 ? 37.2 : below50 ? 32.2 : 32.1;
  const double c3 = below10 ? (re_r < 1.0 ? 0.0 : 0.0418) : 0.0;
  return c1 / std::sqrt(re_r) + c2 / re_r + c3 * re_r;
}

// Relaxation rate lambda (in u*/d) of d omega/dt = lambda omega_r; finite as
// |omega_r| -> 0, where C_t |omega_r| -> 64 pi / Re*.
inline double spin_relaxation_rate(double relative_spin, double re_star, double s) {
  const double re_r = re_star * relative_spin / 4.0;
  const double stokes = 64.0 * M_PI / re_star;
  const double table = rotational_drag_coefficient(re_r) * relative_spin;
  return 15.0 / (16.0 * M_PI * s) * (re_r < 1.0 ? stokes : table);
}

} // namespace salto
