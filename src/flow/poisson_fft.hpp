#pragma once
// Direct Poisson solver: real FFT in x, complex FFT in z (after an MPI
// transpose from z-slabs to x-wavenumber slabs), one tridiagonal solve in y per
// wavenumber pair with the modified wavenumbers of the second difference.
#include <fftw3.h>

#include <complex>
#include <memory>
#include <vector>

#include "flow/pressure_solver.hpp"

namespace salto {

struct FftwPlanDeleter {
  void operator()(fftw_plan_s* plan) const { fftw_destroy_plan(plan); }
};
using FftwPlan = std::unique_ptr<fftw_plan_s, FftwPlanDeleter>;

class FftPoissonSolver final : public PressureSolver {
public:
  FftPoissonSolver(const ChannelGrid& grid, MPI_Comm comm);
  void solve(const Field3& rhs, Field3& phi) override;
  [[nodiscard]] std::string name() const override { return "fft"; }

private:
  void transpose_to_z_lines();
  void transpose_to_slabs();
  void solve_tridiagonal_lines();
  // The [kz][j][kx_local] layout of the z transforms: the slab buffer itself on one rank.
  std::complex<double>* z_line_data() {
    return grid_.nranks > 1 ? z_lines_.data() : slab_modes_.data();
  }

  const ChannelGrid& grid_;
  MPI_Comm comm_;
  int nkx_;                // x wavenumbers of the real FFT: nx/2 + 1
  int kx0_ = 0, nkxl_ = 0; // this rank's x-wavenumber range in the z-line layout
  std::vector<int> kx_starts_, kx_sizes_;
  std::vector<double> real_lines_;               // [k][j][i]
  std::vector<std::complex<double>> slab_modes_; // [k][j][kx]
  std::vector<std::complex<double>> z_lines_;    // [kz][j][kx_local], several ranks only
  std::vector<std::complex<double>> send_, recv_;
  std::vector<int> send_counts_, send_displs_, recv_counts_, recv_displs_;
  // LU factors of the y operator for every (kz, kx_local): [kz][j][kx_local].
  std::vector<double> lower_, inv_pivot_, upper_prime_;
  FftwPlan forward_x_, backward_x_, forward_z_, backward_z_;
};

} // namespace salto
