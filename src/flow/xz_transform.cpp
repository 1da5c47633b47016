#include "flow/xz_transform.hpp"

#include <algorithm>

namespace salto {

XzTransform::XzTransform(const ChannelGrid& grid, MPI_Comm comm)
    : grid_(grid), comm_(comm), nkx_(grid.nx / 2 + 1) {
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz, nzl = grid.nz_local;
  const int nranks = grid.nranks;
  split_evenly(nkx_, nranks, kx_sizes_, kx_starts_);
  kx0_ = kx_starts_[grid.rank];
  nkxl_ = kx_sizes_[grid.rank];

  real_lines_.resize(static_cast<std::size_t>(nx) * ny * nzl);
  slab_modes_.resize(static_cast<std::size_t>(nkx_) * ny * nzl);
  // With one rank the slab layout is already [m][j][a]: no transpose.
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
  // Estimated plans, not measured: a measured plan is chosen by timing, so
  // two runs of one case could take different plans and differ by 1e-14
  // after a few steps, and a continued run would not be the run it
  // continues. On SIMD-aligned buffers the estimated plans are as fast
  // (thesis grid, 2 ranks: pressure solve 1.06 / 1.03 s against 1.09 / 0.99 s
  // measured, 30 steps; docs/performance.md).
  const unsigned flags = FFTW_ESTIMATE;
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
}

void XzTransform::transpose_to_z_lines() {
  const int ny = grid_.ny, nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    std::complex<double>* out = send_.data() + send_displs_[r];
    for (int k = 0; k < nzl; ++k)
      for (int j = 0; j < ny; ++j) {
        const auto* row = slab_modes_.data() + (static_cast<std::size_t>(k) * ny + j) * nkx_;
        out = std::copy(row + kx_starts_[r], row + kx_starts_[r] + kx_sizes_[r], out);
      }
  }
  MPI_Alltoallv(send_.data(), send_counts_.data(), send_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                recv_.data(), recv_counts_.data(), recv_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::complex<double>* in = recv_.data() + recv_displs_[r];
    for (int k = 0; k < grid_.slab_sizes[r]; ++k)
      for (int j = 0; j < ny; ++j, in += nkxl_)
        std::copy(in, in + nkxl_,
                  z_lines_.data() +
                      (static_cast<std::size_t>(grid_.slab_starts[r] + k) * ny + j) * nkxl_);
  }
}

void XzTransform::transpose_to_slabs() {
  const int ny = grid_.ny, nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    std::complex<double>* out = recv_.data() + recv_displs_[r];
    for (int k = 0; k < grid_.slab_sizes[r]; ++k)
      for (int j = 0; j < ny; ++j) {
        const auto* line =
            z_lines_.data() + (static_cast<std::size_t>(grid_.slab_starts[r] + k) * ny + j) * nkxl_;
        out = std::copy(line, line + nkxl_, out);
      }
  }
  MPI_Alltoallv(recv_.data(), recv_counts_.data(), recv_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                send_.data(), send_counts_.data(), send_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::complex<double>* in = send_.data() + send_displs_[r];
    for (int k = 0; k < nzl; ++k)
      for (int j = 0; j < ny; ++j, in += kx_sizes_[r])
        std::copy(in, in + kx_sizes_[r],
                  slab_modes_.data() + (static_cast<std::size_t>(k) * ny + j) * nkx_ +
                      kx_starts_[r]);
  }
}

void XzTransform::forward(const Field3& field, Spectrum& out) {
  forward_in_place(field);
  const std::complex<double>* z = z_line_data();
  out.assign(z, z + spectrum_size());
}

void XzTransform::inverse(const Spectrum& in, Field3& field) {
  std::copy(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(spectrum_size()), z_line_data());
  inverse_in_place(field);
}

void XzTransform::forward_in_place(const Field3& field) {
  const int nx = grid_.nx, ny = grid_.ny, nzl = grid_.nz_local;
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double* src = field.data() + field.index(0, j, k);
      std::copy(src, src + nx, real_lines_.data() + (static_cast<std::size_t>(k) * ny + j) * nx);
    }
  fftw_execute(forward_x_.get());
  if (grid_.nranks > 1) transpose_to_z_lines();
  if (nkxl_ > 0) fftw_execute(forward_z_.get());
}

void XzTransform::inverse_in_place(Field3& field) {
  const int nx = grid_.nx, ny = grid_.ny, nzl = grid_.nz_local;
  if (nkxl_ > 0) fftw_execute(backward_z_.get());
  if (grid_.nranks > 1) transpose_to_slabs();
  fftw_execute(backward_x_.get());
  const double norm = 1.0 / (static_cast<double>(nx) * grid_.nz);
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double* src = real_lines_.data() + (static_cast<std::size_t>(k) * ny + j) * nx;
      double* dst = field.data() + field.index(0, j, k);
      for (int i = 0; i < nx; ++i)
        dst[i] = src[i] * norm;
    }
}

} // namespace salto
