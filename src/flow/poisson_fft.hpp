#pragma once
// Direct Poisson solver: the x-z Fourier transform (flow/xz_transform.hpp),
// one tridiagonal solve in y per wavenumber pair, with the x-z eigenvalues of
// the scheme's second derivative (the modified wavenumbers k'^2 of fd2 or
// compact6, the exact kappa^2 of spectral), so D G phi = rhs holds in the
// scheme's own divergence and gradient.
#include <complex>
#include <vector>

#include "flow/pressure_solver.hpp"
#include "flow/xz_scheme.hpp"
#include "flow/xz_transform.hpp"

namespace salto {

class FftPoissonSolver final : public PressureSolver {
public:
  FftPoissonSolver(const ChannelGrid& grid, MPI_Comm comm, XzScheme scheme = XzScheme::Fd2);
  void solve(const Field3& rhs, Field3& phi) override;
  // The same solve on a spectrum in place (rhs in, phi out).
  void solve_spectrum(Spectrum& modes) const;
  // The same on spectrum_size() modes in the [j][a][m] layout.
  void solve_modes(std::complex<double>* modes) const;
  [[nodiscard]] std::string name() const override { return "fft"; }
  XzTransform& transform() { return transform_; }

private:
  const ChannelGrid& grid_;
  XzTransform transform_;
  // LU factors of the y operator for every (m, a): [j][a][m].
  std::vector<double> lower_, inv_pivot_, upper_prime_;
  Spectrum modes_; // solve's right-hand side, then its solution
};

} // namespace salto
