#include "flow/poisson_fft.hpp"

#include <numeric>

#include "flow/wall_normal_stencil.hpp"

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
    lower_[j] = j > 0 ? wall_normal::centre_south(grid, j, 1.0) : 0.0;
    upper[j] = j < ny - 1 ? wall_normal::centre_north(grid, j, 1.0) : 0.0;
    diag0[j] = -(lower_[j] + upper[j]);
  }
  for (int m = 0; m < nz; ++m) {
    for (int a = 0; a < nkxl; ++a) {
      const double lambda = -(ox.second[a] + oz.second[m]);
      const bool singular = (kx0 + a == 0 && m == 0);
      double prev_upper = 0.0;
      for (int j = 0; j < ny; ++j) {
        const std::size_t idx = (static_cast<std::size_t>(j) * nkxl + a) * nz + m;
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
  // The Thomas sweeps over j, each row a plane of independent (m, a) modes.
  const int ny = grid_.ny;
  const std::size_t plane = transform_.plane_size();
  const double* ip = inv_pivot_.data();
  const double* up = upper_prime_.data();
  // Pinned row of the mean mode: phi = 0 there, so row 1 sees no coupling to it.
  if (transform_.kx_start() == 0 && plane > 0) modes[0] = 0.0;
  for (std::size_t q = 0; q < plane; ++q)
    modes[q] *= ip[q];
  for (int j = 1; j < ny; ++j) {
    auto* row = modes + j * plane;
    const auto* prev = row - plane;
    const double* ipj = ip + j * plane;
    const double l = lower_[j];
    for (std::size_t q = 0; q < plane; ++q)
      row[q] = (row[q] - l * prev[q]) * ipj[q];
  }
  for (int j = ny - 2; j >= 0; --j) {
    auto* row = modes + j * plane;
    const auto* next = row + plane;
    const double* upj = up + j * plane;
    for (std::size_t q = 0; q < plane; ++q)
      row[q] -= upj[q] * next[q];
  }
}

void FftPoissonSolver::solve(const Field3& rhs, Field3& phi) {
  transform_.forward(rhs, modes_);
  solve_modes(modes_.data());
  transform_.inverse(modes_, phi);
}

} // namespace salto
