#pragma once
// The pressure operator -vol L of the finest multigrid level, matrix-free: its
// product (the CG's and the level's residuals) and its zebra y-line
// Gauss-Seidel sweep (the level's smoother). The coefficients depend only on j
// because dx and dz are uniform, so both read little more than the vectors:
// about half the bytes of PETSc's assembled product and a quarter of ILU(0)'s.
//
// The zebra sweep colours the y lines (i, k) by the parity of i + k and solves
// every line of one colour exactly (tridiagonal, the x and z neighbours on the
// right-hand side), then every line of the other. y is the strongly coupled
// direction next to the walls: exact line solves there, red-black in x-z.
#include <mpi.h>

#include <vector>

#include "core/grid.hpp"
#include "flow/pressure_multigrid.hpp"

namespace salto {

class PressureStencil {
public:
  // The operator of one level (its x-z cells; y is the grid's). Every rank
  // must own at least one of the level's z planes.
  PressureStencil(const ChannelGrid& g, const PressureLevel& level, MPI_Comm comm);
  // The colouring closes around the periodic x and z only for even nx and nz.
  [[nodiscard]] static bool zebra_applies(const PressureLevel& level, int nranks) {
    return level.nx % 2 == 0 && level.nz % 2 == 0 && level.nz >= nranks;
  }
  // z = M^-1 r, one sweep from z = 0; arrays in the PETSc row order (y fastest,
  // then x, then the local z planes). red_first: lines with i + k even first;
  // the sweep in the other order is its transpose, as a symmetric V-cycle needs.
  void zebra_sweep(const double* r, double* z, bool red_first);
  // One zebra sweep of A x = b from the x given, in place: the same as
  // x += M^-1 (b - A x) with zebra_sweep's M, without forming the residual.
  void zebra_sweep_from(const double* b, double* x, bool red_first);
  // y = -vol L x, the assembled matrix's product (same row order).
  void multiply(const double* x, double* y);

private:
  template <bool with_neighbours> void solve_lines(const double* r, double* z, int colour);
  void exchange_planes(const double* z);

  PressureLevel level_;
  int ny_;
  MPI_Comm comm_;
  // Per j: the couplings to the x, z, south and north neighbours, the
  // diagonal, and the Thomas factors of the line operator.
  std::vector<double> couple_x_, couple_z_, couple_south_, couple_north_, diagonal_;
  std::vector<double> lower_, inv_pivot_, upper_prime_;
  std::vector<double> below_, above_; // the planes k0 - 1 and k0 + nz_local
};

} // namespace salto
