#pragma once
// Spin relaxation by the rotational drag of a sphere (Yamamoto et al. 2001,
// table as coded in RocfluMacro's ppiclf_user_Torque.f):
//   d omega_p/dt = (15 / (16 pi s)) C_t(Re_r) |omega_r| omega_r,
//   C_t = C1/sqrt(Re_r) + C2/Re_r + C3 Re_r,  Re_r = Re* |omega_r| / 4,
// which reduces to the Stokes rotlet T = 8 pi mu a^3 omega_r for Re_r < 1.
#include <cmath>

namespace salto {

inline double rotational_drag_coefficient(double re_r) {
  struct Row {
    double upper, c1, c2, c3;
  };
  static constexpr Row table[] = {{1.0, 0.0, 16.0 * M_PI, 0.0},
                                  {10.0, 0.0, 16.0 * M_PI, 0.0418},
                                  {20.0, 5.32, 37.2, 0.0},
                                  {50.0, 6.44, 32.2, 0.0},
                                  {1e300, 6.45, 32.1, 0.0}}; // last row frozen beyond 100
  for (const Row& r : table)
    if (re_r < r.upper) return r.c1 / std::sqrt(re_r) + r.c2 / re_r + r.c3 * re_r;
  return 0.0;
}

// Relaxation rate lambda (in u*/d) of d omega/dt = lambda omega_r; finite as
// |omega_r| -> 0, where C_t |omega_r| -> 64 pi / Re*.
inline double spin_relaxation_rate(double relative_spin, double re_star, double s) {
  const double re_r = re_star * relative_spin / 4.0;
  const double ct_times_spin =
      re_r < 1.0 ? 64.0 * M_PI / re_star : rotational_drag_coefficient(re_r) * relative_spin;
  return 15.0 / (16.0 * M_PI * s) * ct_times_spin;
}

} // namespace salto
