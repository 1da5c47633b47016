#include "flow/xz_transform.hpp"

#include <algorithm>

namespace salto {

XzTransform::XzTransform(const ChannelGrid& grid, MPI_Comm comm, unsigned planner)
    : grid_(grid), comm_(comm), nkx_(grid.nx / 2 + 1) {
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz, nzl = grid.nz_local;
  const int nranks = grid.nranks;
  split_evenly(nkx_, nranks, kx_sizes_, kx_starts_);
  kx0_ = kx_starts_[grid.rank];
  nkxl_ = kx_sizes_[grid.rank];

  real_plane_.resize(static_cast<std::size_t>(nx) * nzl);
  x_modes_.resize(static_cast<std::size_t>(nkx_) * nzl);
  // With one rank x_modes_ is already [a][m]: no transpose.
  if (nranks > 1) {
    z_plane_.resize(static_cast<std::size_t>(std::max(nkxl_, 1)) * nz);
    slabs_.resize(static_cast<std::size_t>(nkx_) * ny * nzl);
    lines_.resize(static_cast<std::size_t>(nkxl_) * ny * nz);
  }
  slab_counts_.resize(nranks);
  slab_displs_.resize(nranks);
  line_counts_.resize(nranks);
  line_displs_.resize(nranks);
  for (int r = 0, s_off = 0, l_off = 0; r < nranks; ++r) {
    slab_counts_[r] = ny * nzl * kx_sizes_[r];
    line_counts_[r] = ny * grid.slab_sizes[r] * nkxl_;
    slab_displs_[r] = s_off;
    line_displs_[r] = l_off;
    s_off += slab_counts_[r];
    l_off += line_counts_[r];
  }

  auto* modes = reinterpret_cast<fftw_complex*>(x_modes_.data());
  auto* zp = reinterpret_cast<fftw_complex*>(z_data());
  // Estimated plans in runs, not measured: a measured plan is chosen by
  // timing, so two runs of one case could take different plans and differ
  // by 1e-14 after a few steps, and a continued run would not be the run it
  // continues. The plans are made on FFTW-aligned buffers, so they take
  // the SIMD kernels. (FFTW_MEASURE may overwrite the buffers: nothing is
  // in them yet.)
  const unsigned flags = planner;
  // The x transforms write and read x_modes_ as [kx][k], so every z line of
  // a plane is contiguous: FFTW's estimated plans for contiguous z lines ran
  // the inverse z transform 1.9x faster than for lines side by side (thesis
  // plane, 120 x 100), and the transpose moves whole blocks of kx.
  forward_x_.reset(fftw_plan_many_dft_r2c(1, &nx, nzl, real_plane_.data(), nullptr, 1, nx, modes,
                                          nullptr, nzl, 1, flags));
  backward_x_.reset(fftw_plan_many_dft_c2r(1, &nx, nzl, modes, nullptr, nzl, 1, real_plane_.data(),
                                           nullptr, 1, nx, flags));
  const int lines_z = std::max(nkxl_, 1);
  forward_z_.reset(fftw_plan_many_dft(1, &nz, lines_z, zp, nullptr, 1, nz, zp, nullptr, 1, nz,
                                      FFTW_FORWARD, flags));
  backward_z_.reset(fftw_plan_many_dft(1, &nz, lines_z, zp, nullptr, 1, nz, zp, nullptr, 1, nz,
                                       FFTW_BACKWARD, flags));
}

void XzTransform::forward_x(const Field3& field, int j) {
  const int nx = grid_.nx;
  for (int k = 0; k < grid_.nz_local; ++k) {
    const double* src = field.data() + field.index(0, j, k);
    std::copy(src, src + nx, real_plane_.data() + static_cast<std::size_t>(k) * nx);
  }
  fftw_execute(forward_x_.get());
}

void XzTransform::inverse_x(int j, Field3& field) {
  const int nx = grid_.nx;
  fftw_execute(backward_x_.get());
  const double norm = 1.0 / (static_cast<double>(nx) * grid_.nz);
  for (int k = 0; k < grid_.nz_local; ++k) {
    const double* src = real_plane_.data() + static_cast<std::size_t>(k) * nx;
    double* dst = field.data() + field.index(0, j, k);
    for (int i = 0; i < nx; ++i)
      dst[i] = src[i] * norm;
  }
}

void XzTransform::pack_x_modes(int j) {
  const std::size_t nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::size_t n = kx_sizes_[r] * nzl;
    const auto* block = x_modes_.data() + kx_starts_[r] * nzl;
    std::copy(block, block + n, slabs_.data() + slab_displs_[r] + j * n);
  }
}

void XzTransform::unpack_x_modes(int j) {
  const std::size_t nzl = grid_.nz_local;
  for (int r = 0; r < grid_.nranks; ++r) {
    const std::size_t n = kx_sizes_[r] * nzl;
    const auto* in = slabs_.data() + slab_displs_[r] + j * n;
    std::copy(in, in + n, x_modes_.data() + kx_starts_[r] * nzl);
  }
}

void XzTransform::unpack_z_plane(int j) {
  const int nz = grid_.nz;
  for (int r = 0; r < grid_.nranks; ++r) {
    const int nk = grid_.slab_sizes[r];
    const auto* in = lines_.data() + line_displs_[r] + static_cast<std::size_t>(j) * nk * nkxl_;
    for (int a = 0; a < nkxl_; ++a, in += nk)
      std::copy(in, in + nk,
                z_plane_.data() + static_cast<std::size_t>(a) * nz + grid_.slab_starts[r]);
  }
}

void XzTransform::pack_z_plane(int j) {
  const int nz = grid_.nz;
  for (int r = 0; r < grid_.nranks; ++r) {
    const int nk = grid_.slab_sizes[r];
    auto* out = lines_.data() + line_displs_[r] + static_cast<std::size_t>(j) * nk * nkxl_;
    for (int a = 0; a < nkxl_; ++a) {
      const auto* line = z_plane_.data() + static_cast<std::size_t>(a) * nz + grid_.slab_starts[r];
      out = std::copy(line, line + nk, out);
    }
  }
}

void XzTransform::forward_z(int j, Spectrum& out) {
  if (nkxl_ > 0) fftw_execute(forward_z_.get());
  const std::complex<double>* z = z_data();
  std::copy(z, z + plane_size(), out.data() + j * plane_size());
}

void XzTransform::forward(const Field3& field, Spectrum& out) {
  const int ny = grid_.ny;
  out.resize(spectrum_size());
  if (grid_.nranks == 1) {
    for (int j = 0; j < ny; ++j) {
      forward_x(field, j);
      forward_z(j, out);
    }
    return;
  }
  for (int j = 0; j < ny; ++j) {
    forward_x(field, j);
    pack_x_modes(j);
  }
  MPI_Alltoallv(slabs_.data(), slab_counts_.data(), slab_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                lines_.data(), line_counts_.data(), line_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int j = 0; j < ny; ++j) {
    unpack_z_plane(j);
    forward_z(j, out);
  }
}

void XzTransform::inverse(const Spectrum& in, Field3& field) {
  const std::size_t n = plane_size();
  inverse_from(
      [&](int j, std::complex<double>* plane) {
        std::copy(in.begin() + static_cast<std::ptrdiff_t>(j * n),
                  in.begin() + static_cast<std::ptrdiff_t>((j + 1) * n), plane);
      },
      field);
}

void XzTransform::inverse_from(const PlaneFill& fill, Field3& field) {
  const int ny = grid_.ny;
  for (int j = 0; j < ny; ++j) {
    fill(j, z_data());
    if (nkxl_ > 0) fftw_execute(backward_z_.get());
    if (grid_.nranks == 1)
      inverse_x(j, field);
    else
      pack_z_plane(j);
  }
  if (grid_.nranks == 1) return;
  MPI_Alltoallv(lines_.data(), line_counts_.data(), line_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                slabs_.data(), slab_counts_.data(), slab_displs_.data(), MPI_C_DOUBLE_COMPLEX,
                comm_);
  for (int j = 0; j < ny; ++j) {
    unpack_x_modes(j);
    inverse_x(j, field);
  }
}

} // namespace salto
