#pragma once
// The Orr-Sommerfeld eigenproblem of plane Poiseuille flow, for verifying the
// whole LES step against linear stability theory. In the theory's units
// (half-height h, centreline velocity U_c, walls at y = -1 and 1, base flow
// U = 1 - y^2), a perturbation v = v^(y) exp(i alpha (x - c t)) obeys
//   (U - c)(D^2 - alpha^2) v^ - U'' v^ = (D^2 - alpha^2)^2 v^ / (i alpha Re),
// v^ = Dv^ = 0 at the walls, Re = U_c h / nu. Solved by Chebyshev collocation
// with v^ = (1 - y^2) f (the clamped conditions built in, after Trefethen 2000,
// Spectral Methods in MATLAB, ch. 14) and the generalised eigenproblem reduced
// to B^-1 A. At Re = 10^4, alpha = 1 the least stable mode has
// c = 0.23752649 + 0.00373967 i (Orszag 1971).
#include <complex>
#include <vector>

namespace salto {

class OrrSommerfeldMode {
public:
  // The mode of largest growth rate alpha Im(c), from n Chebyshev intervals.
  OrrSommerfeldMode(double reynolds, double alpha, int n);

  [[nodiscard]] std::complex<double> phase_speed() const { return c_; } // c, in U_c
  [[nodiscard]] double alpha() const { return alpha_; }
  // v^ and dv^/dy at y in [-1, 1], scaled so that max |v^| = 1 (real there).
  [[nodiscard]] std::complex<double> v(double y) const;
  [[nodiscard]] std::complex<double> dv_dy(double y) const;
  // The streamwise velocity the mode carries: continuity, i alpha u^ + Dv^ = 0.
  [[nodiscard]] std::complex<double> u(double y) const {
    return std::complex<double>(0.0, 1.0) * dv_dy(y) / alpha_;
  }

private:
  // The polynomial through the Chebyshev points' values at y.
  [[nodiscard]] std::complex<double> interpolate(const std::vector<std::complex<double>>& values,
                                                 double y) const;
  double alpha_;
  std::complex<double> c_;
  std::vector<double> nodes_;            // y_j = cos(pi j / n), j = 0..n
  std::vector<std::complex<double>> f_;  // f = v^ / (1 - y^2) at the nodes (0 at the walls)
  std::vector<std::complex<double>> df_; // df/dy at the nodes
};

} // namespace salto
