#include "flow/poisson_fft.hpp"

#include <numeric>

namespace salto {

FftPoissonSolver::FftPoissonSolver(const ChannelGrid& grid, MPI_Comm comm, XzScheme scheme)
    : grid_(grid), transform_(grid, comm) {
  const int ny = grid.ny, nz = grid.nz, nkxl = transform_.nkx_local();
  const int kx0 = transform_.kx_start();
  std::vector<int> kx(nkxl), kz(nz);
  std::iota(kx.begin(), kx.end(), kx0);
  std::iota(kz.begin(), kz.end(), 0);
  const AxisOperators ox(scheme, grid.nx, grid.dx, kx), oz(scheme, grid.nz, grid.dz, kz);

  // Factorise the y operator for each wavenumber pair once.
  const std::size_t n_lu = static_cast<std::size_t>(nkxl) * ny * nz;
  lower_.resize(static_cast<std::size_t>(ny));
  inv_pivot_.resize(n_lu);
  upper_prime_.resize(n_lu);
  std::vector<double> upper(ny), diag0(ny);
  for (int j = 0; j < ny; ++j) {
    lower_[j] = j > 0 ? 1.0 / (grid.dyf(j) * grid.dyc(j)) : 0.0;
    upper[j] = j < ny - 1 ? 1.0 / (grid.dyf(j + 1) * grid.dyc(j)) : 0.0;
    diag0[j] = -(lower_[j] + upper[j]);
  }
  for (int m = 0; m < nz; ++m) {
    for (int a = 0; a < nkxl; ++a) {
      const double lambda = -(ox.second[a] + oz.second[m]);
      const bool singular = (kx0 + a == 0 && m == 0);
      double prev_upper = 0.0;
      for (int j = 0; j < ny; ++j) {
        const std::size_t idx = (static_cast<std::size_t>(m) * ny + j) * nkxl + a;
        // The mean mode is fixed by pinning phi at the first row.
        const double d = singular && j == 0 ? 1.0 : diag0[j] - lambda;
        const double up = singular && j == 0 ? 0.0 : upper[j];
        const double lo = singular && j == 1 ? 0.0 : lower_[j];
        const double pivot = d - (j > 0 ? lo * prev_upper : 0.0);
        inv_pivot_[idx] = 1.0 / pivot;
        upper_prime_[idx] = up / pivot;
        prev_upper = upper_prime_[idx];
      }
    }
  }
}

void FftPoissonSolver::solve_spectrum(Spectrum& modes) const {
  solve_modes(modes.data());
}

void FftPoissonSolver::solve_modes(std::complex<double>* modes) const {
  const int ny = grid_.ny, nz = grid_.nz, na = transform_.nkx_local();
  const std::size_t plane = static_cast<std::size_t>(ny) * na;
  for (int m = 0; m < nz; ++m) {
    auto* base = modes + m * plane;
    const double* ip = inv_pivot_.data() + m * plane;
    const double* up = upper_prime_.data() + m * plane;
    const bool has_mean = (m == 0 && transform_.kx_start() == 0 && na > 0);
    // Pinned row of the mean mode: phi = 0 there, so row 1 sees no coupling to it.
    if (has_mean) base[0] = 0.0;
    for (int a = 0; a < na; ++a)
      base[a] *= ip[a];
    for (int j = 1; j < ny; ++j) {
      auto* row = base + static_cast<std::size_t>(j) * na;
      const auto* prev = row - na;
      const double* ipj = ip + static_cast<std::size_t>(j) * na;
      const double l = lower_[j];
      for (int a = 0; a < na; ++a)
        row[a] = (row[a] - l * prev[a]) * ipj[a];
    }
    for (int j = ny - 2; j >= 0; --j) {
      auto* row = base + static_cast<std::size_t>(j) * na;
      const auto* next = row + na;
      const double* upj = up + static_cast<std::size_t>(j) * na;
      for (int a = 0; a < na; ++a)
        row[a] -= upj[a] * next[a];
    }
  }
}

void FftPoissonSolver::solve(const Field3& rhs, Field3& phi) {
  // In the transform's own buffer: no copy of the spectrum either way.
  transform_.forward_in_place(rhs);
  solve_modes(transform_.buffer());
  transform_.inverse_in_place(phi);
}

} // namespace salto
