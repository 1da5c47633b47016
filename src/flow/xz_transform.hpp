#pragma once
// The Fourier transform of a field over the periodic directions x and z: a
// real FFT along x, an MPI transpose from z-slabs to x-wavenumber slabs, a
// complex FFT along z. The spectrum is laid out [m][j][a]: z wavenumber index
// m = 0..nz-1, cell row j = 0..ny-1, local x wavenumber a (kx = kx_start + a).
// The pressure solve and the high-order x-z operators share it.
#include <fftw3.h>
#include <mpi.h>

#include <complex>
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
  XzTransform(const ChannelGrid& grid, MPI_Comm comm);
  // Rows 0..ny-1 of the local slab's interior into `out` (resized).
  void forward(const Field3& field, Spectrum& out);
  // The inverse, normalised: rows 0..ny-1 of `field`'s interior; ghosts untouched.
  void inverse(const Spectrum& in, Field3& field);
  // The same without a copy of the spectrum: forward_in_place leaves it in
  // buffer(); inverse_in_place transforms what was written there.
  void forward_in_place(const Field3& field);
  void inverse_in_place(Field3& field);
  std::complex<double>* buffer() { return z_line_data(); }

  [[nodiscard]] std::size_t spectrum_size() const {
    return static_cast<std::size_t>(nkxl_) * grid_.ny * grid_.nz;
  }
  [[nodiscard]] int nkx() const { return nkx_; }        // nx/2 + 1
  [[nodiscard]] int nkx_local() const { return nkxl_; } // this rank's x wavenumbers
  [[nodiscard]] int kx_start() const { return kx0_; }   // the first of them
  [[nodiscard]] const ChannelGrid& grid() const { return grid_; }

private:
  void transpose_to_z_lines();
  void transpose_to_slabs();
  // The [m][j][a] layout of the z transforms: the slab buffer itself on one rank.
  std::complex<double>* z_line_data() {
    return grid_.nranks > 1 ? z_lines_.data() : slab_modes_.data();
  }

  const ChannelGrid& grid_;
  MPI_Comm comm_;
  int nkx_;
  int kx0_ = 0, nkxl_ = 0;
  std::vector<int> kx_starts_, kx_sizes_;
  FftwBuffer<double> real_lines_;               // [k][j][i]
  FftwBuffer<std::complex<double>> slab_modes_; // [k][j][kx]
  FftwBuffer<std::complex<double>> z_lines_;    // [m][j][a], several ranks only
  Spectrum send_, recv_;
  std::vector<int> send_counts_, send_displs_, recv_counts_, recv_displs_;
  FftwPlan forward_x_, backward_x_, forward_z_, backward_z_;
};

} // namespace salto
