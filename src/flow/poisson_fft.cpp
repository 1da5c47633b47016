#include "flow/poisson_fft.hpp"

#include <cmath>

namespace salto {

FftPoissonSolver::FftPoissonSolver(const ChannelGrid& grid, MPI_Comm comm)
    : grid_(grid), comm_(comm), nkx_(grid.nx / 2 + 1) {
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz, nzl = grid.nz_local;
  const int nranks = grid.nranks;
  kx_starts_.resize(nranks);
  kx_sizes_.resize(nranks);
  for (int r = 0, start = 0; r < nranks; ++r) {
    kx_sizes_[r] = nkx_ / nranks + (r < nkx_ % nranks ? 1 : 0);
    kx_starts_[r] = start;
    start += kx_sizes_[r];
  }
  kx0_ = kx_starts_[grid.rank];
  nkxl_ = kx_sizes_[grid.rank];

  real_lines_.resize(static_cast<std::size_t>(nx) * ny * nzl);
  slab_modes_.resize(static_cast<std::size_t>(nkx_) * ny * nzl);
  // With one rank the slab layout is already [kz][j][kx]: no transpose.
  if (nranks > 1) z_lines_.resize(static_cast<std::size_t>(std::max(nkxl_, 1)) * ny * nz);
  send_.resize(slab_modes_.size());
  recv_.resize(z_lines_.size());
  send_counts_.resize(nranks);
  send_displs_.resize(nranks);
  recv_counts_.resize(nranks);
  recv_displs_.resize(nranks);
  for (int r = 0, s_off = 0, r_off = 0; r < nranks; ++r) {
    send_counts_[r] = nzl * ny * kx_sizes_[r];
    recv_counts_[r] = grid.slab_sizes[r] * ny * nkxl_;
    send_displs_[r] = s_off;
    recv_displs_[r] = r_off;
    s_off += send_counts_[r];
    r_off += recv_counts_[r];
  }

  auto* modes = reinterpret_cast<fftw_complex*>(slab_modes_.data());
  auto* zl = reinterpret_cast<fftw_complex*>(z_line_data());
  const int lines_x = ny * nzl;
  // FFTW_MEASURE overwrites the buffers while planning; they hold no data yet.
  const unsigned flags = FFTW_MEASURE;
  forward_x_.reset(fftw_plan_many_dft_r2c(1, &nx, lines_x, real_lines_.data(), nullptr, 1, nx,
                                          modes, nullptr, 1, nkx_, flags));
  backward_x_.reset(fftw_plan_many_dft_c2r(1, &nx, lines_x, modes, nullptr, 1, nkx_,
                                           real_lines_.data(), nullptr, 1, nx, flags));
  // z transforms along the slowest index: stride ny * nkxl, lines side by side.
  const int lines_z = std::max(nkxl_, 1) * ny;
  forward_z_.reset(fftw_plan_many_dft(1, &nz, lines_z, zl, nullptr, lines_z, 1, zl, nullptr,
                                      lines_z, 1, FFTW_FORWARD, flags));
  backward_z_.reset(fftw_plan_many_dft(1, &nz, lines_z, zl, nullptr, lines_z, 1, zl, nullptr,
                                       lines_z, 1, FFTW_BACKWARD, flags));

  // Factorise the y operator for each wavenumber pair once.
  const std::size_t n_lu = static_cast<std::size_t>(nkxl_) * ny * nz;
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
    const double sz = std::sin(M_PI * m / nz);
    const double lambda_z = 4.0 / (grid.dz * grid.dz) * sz * sz;
    for (int a = 0; a < nkxl_; ++a) {
      const double sx = std::sin(M_PI * (kx0_ + a) / nx);
      const double lambda = lambda_z + 4.0 / (grid.dx * grid.dx) * sx * sx;
      const bool singular = (kx0_ + a == 0 && m == 0);
      double prev_upper = 0.0;
      for (int j = 0; j < ny; ++j) {
        const std::size_t idx = (static_cast<std::size_t>(m) * ny + j) * nkxl_ + a;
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

void FftPoissonSolver::transpose_to_z_lines() {
  const int ny = grid_.ny, nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    std::complex<double>* out = send_.data() + send_displs_[r];
    for (int k = 0; k < nzl; ++k)
      for (int j = 0; j < ny; ++j) {
        const auto* row = slab_modes_.data() + (static_cast<std::size_t>(k) * ny + j) * nkx_;
        for (int a = 0; a < kx_sizes_[r]; ++a)
          *out++ = row[kx_starts_[r] + a];
      }
  }
  MPI_Alltoallv(send_.data(), send_counts_.data(), send_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                recv_.data(), recv_counts_.data(), recv_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::complex<double>* in = recv_.data() + recv_displs_[r];
    for (int k = 0; k < grid_.slab_sizes[r]; ++k)
      for (int j = 0; j < ny; ++j)
        for (int a = 0; a < nkxl_; ++a)
          z_lines_[(static_cast<std::size_t>(grid_.slab_starts[r] + k) * ny + j) * nkxl_ + a] =
              *in++;
  }
}

void FftPoissonSolver::transpose_to_slabs() {
  const int ny = grid_.ny, nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    std::complex<double>* out = recv_.data() + recv_displs_[r];
    for (int k = 0; k < grid_.slab_sizes[r]; ++k)
      for (int j = 0; j < ny; ++j)
        for (int a = 0; a < nkxl_; ++a)
          *out++ =
              z_lines_[(static_cast<std::size_t>(grid_.slab_starts[r] + k) * ny + j) * nkxl_ + a];
  }
  MPI_Alltoallv(recv_.data(), recv_counts_.data(), recv_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                send_.data(), send_counts_.data(), send_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::complex<double>* in = send_.data() + send_displs_[r];
    for (int k = 0; k < nzl; ++k)
      for (int j = 0; j < ny; ++j) {
        auto* row = slab_modes_.data() + (static_cast<std::size_t>(k) * ny + j) * nkx_;
        for (int a = 0; a < kx_sizes_[r]; ++a)
          row[kx_starts_[r] + a] = *in++;
      }
  }
}

void FftPoissonSolver::solve_tridiagonal_lines() {
  const int ny = grid_.ny, nz = grid_.nz, na = nkxl_;
  const std::size_t plane = static_cast<std::size_t>(ny) * na;
  std::complex<double>* data = z_line_data();
  for (int m = 0; m < nz; ++m) {
    auto* base = data + m * plane;
    const double* ip = inv_pivot_.data() + m * plane;
    const double* up = upper_prime_.data() + m * plane;
    const bool has_mean = (m == 0 && kx0_ == 0);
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
  const int nx = grid_.nx, ny = grid_.ny, nzl = grid_.nz_local;
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double* src = rhs.data() + rhs.index(0, j, k);
      std::copy(src, src + nx, real_lines_.data() + (static_cast<std::size_t>(k) * ny + j) * nx);
    }
  fftw_execute(forward_x_.get());
  if (grid_.nranks > 1) transpose_to_z_lines();
  if (nkxl_ > 0) fftw_execute(forward_z_.get());
  solve_tridiagonal_lines();
  if (nkxl_ > 0) fftw_execute(backward_z_.get());
  if (grid_.nranks > 1) transpose_to_slabs();
  fftw_execute(backward_x_.get());
  const double norm = 1.0 / (static_cast<double>(nx) * grid_.nz);
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double* src = real_lines_.data() + (static_cast<std::size_t>(k) * ny + j) * nx;
      double* dst = phi.data() + phi.index(0, j, k);
      for (int i = 0; i < nx; ++i)
        dst[i] = src[i] * norm;
    }
}

} // namespace salto
