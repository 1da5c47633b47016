#pragma once
// The Fourier transform of a field over the periodic directions x and z: a
// real FFT along x, an MPI transpose from z-slabs to x-wavenumber slabs, a
// complex FFT along z. The spectrum is laid out [j][a][m]: cell row
// j = 0..ny-1, local x wavenumber a (kx = kx_start + a), z wavenumber index
// m = 0..nz-1. The pressure solve and the high-order x-z operators share it.
//
// The transforms run one x-z plane (one row j) at a time in plane-sized
// buffers that stay in cache: a whole-field transform reads the field and
// writes the spectrum once (or the reverse), where a transform of the whole
// field per direction streamed it through memory four times.
#include <fftw3.h>
#include <mpi.h>

#include <complex>
#include <functional>
#include <memory>
#include <new>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

struct FftwPlanDeleter {
  void operator()(fftw_plan_s* plan) const { fftw_destroy_plan(plan); }
};
using FftwPlan = std::unique_ptr<fftw_plan_s, FftwPlanDeleter>;

using Spectrum = std::vector<std::complex<double>>;

// Storage from fftw_malloc, aligned for FFTW's SIMD kernels whatever malloc
// returns: a plan is chosen for its arrays' alignment (an estimated plan on
// 16-byte aligned vectors ran the pressure solve 30 % slower), and buffers
// aligned otherwise from run to run would run other kernels and round otherwise.
template <class T> struct FftwAllocator {
  using value_type = T;
  FftwAllocator() = default;
  template <class U> explicit FftwAllocator(const FftwAllocator<U>& /*other*/) {}
  T* allocate(std::size_t n) {
    void* p = fftw_malloc(n * sizeof(T));
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t /*n*/) { fftw_free(p); }
  friend bool operator==(const FftwAllocator&, const FftwAllocator&) { return true; }
};
template <class T> using FftwBuffer = std::vector<T, FftwAllocator<T>>;

class XzTransform {
public:
  // Writes the nkx_local() * nz modes of row j, [a][m], into `plane`.
  using PlaneFill = std::function<void(int j, std::complex<double>* plane)>;

  // `planner`: FFTW's planner rigour; salto runs take FFTW_ESTIMATE, whose
  // plans do not depend on timings, so runs repeat bit for bit (the
  // benchmarks compare FFTW_MEASURE).
  XzTransform(const ChannelGrid& grid, MPI_Comm comm, unsigned planner = FFTW_ESTIMATE);
  // Rows 0..ny-1 of the local slab's interior into `out` (resized).
  void forward(const Field3& field, Spectrum& out);
  // The inverse, normalised: rows 0..ny-1 of `field`'s interior; ghosts untouched.
  void inverse(const Spectrum& in, Field3& field);
  // The inverse of a spectrum that `fill` forms plane by plane, so a
  // spectrum that is a product of others never exists whole.
  void inverse_from(const PlaneFill& fill, Field3& field);

  [[nodiscard]] std::size_t plane_size() const {
    return static_cast<std::size_t>(nkxl_) * grid_.nz;
  }
  [[nodiscard]] std::size_t spectrum_size() const { return plane_size() * grid_.ny; }
  [[nodiscard]] int nkx() const { return nkx_; }        // nx/2 + 1
  [[nodiscard]] int nkx_local() const { return nkxl_; } // this rank's x wavenumbers
  [[nodiscard]] int kx_start() const { return kx0_; }   // the first of them
  [[nodiscard]] const ChannelGrid& grid() const { return grid_; }

private:
  // Row j of the field into x_modes_ ([kx][k]), and the reverse.
  void forward_x(const Field3& field, int j);
  void inverse_x(int j, Field3& field);
  // Row j's share of x_modes_ into the send buffer, z_plane_ from the
  // receive buffer (and the reverse, for the inverse transform).
  void pack_x_modes(int j);
  void unpack_z_plane(int j);
  void pack_z_plane(int j);
  void unpack_x_modes(int j);
  void forward_z(int j, Spectrum& out);

  const ChannelGrid& grid_;
  MPI_Comm comm_;
  int nkx_;
  int kx0_ = 0, nkxl_ = 0;
  std::vector<int> kx_starts_, kx_sizes_;
  FftwBuffer<double> real_plane_;            // [k][i] of one row j
  FftwBuffer<std::complex<double>> x_modes_; // [k][kx] of one row j
  FftwBuffer<std::complex<double>> z_plane_; // [m][a] of one row j, several ranks only
  Spectrum slabs_, lines_; // [rank][j][k][a] and [rank][j][m][a]: the transpose's two sides
  std::vector<int> slab_counts_, slab_displs_, line_counts_, line_displs_;
  FftwPlan forward_x_, backward_x_, forward_z_, backward_z_;
  // z_plane_ or, on one rank, x_modes_ itself.
  std::complex<double>* z_data() { return grid_.nranks > 1 ? z_plane_.data() : x_modes_.data(); }
};

} // namespace salto
