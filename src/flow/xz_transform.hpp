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
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

struct FftwPlanDeleter {
  void operator()(fftw_plan_s* plan) const { fftw_destroy_plan(plan); }
};
using FftwPlan = std::unique_ptr<fftw_plan_s, FftwPlanDeleter>;

using Spectrum = std::vector<std::complex<double>>;

// The plans are measured (FFTW_MEASURE: about a third faster than estimated
// ones in the pressure solve), and a measured plan may differ from run to run
// in its rounding (1e-14 after a few steps). A checkpoint keeps each rank's
// wisdom (the plans it chose), and a restart that imports it before planning
// gets the same plans, so it continues bit for bit.
std::string fftw_wisdom();
void import_fftw_wisdom(const std::string& wisdom); // an empty or foreign one is ignored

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
  std::vector<double> real_lines_; // [k][j][i]
  Spectrum slab_modes_;            // [k][j][kx]
  Spectrum z_lines_;               // [m][j][a], several ranks only
  Spectrum send_, recv_;
  std::vector<int> send_counts_, send_displs_, recv_counts_, recv_displs_;
  FftwPlan forward_x_, backward_x_, forward_z_, backward_z_;
};

} // namespace salto
