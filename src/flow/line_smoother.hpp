#pragma once
// Zebra y-line Gauss-Seidel for the pressure operator -vol L on the finest
// multigrid level, matrix-free. The y lines (i, k) are coloured by the parity
// of i + k; one sweep solves every line of one colour exactly (a tridiagonal
// solve, the x and z neighbours on the right-hand side), then every line of
// the other colour. y is the strongly coupled direction next to the walls, so
// exact line solves there and red-black in x-z smooth as well as ILU(0) does
// while reading a quarter of the bytes: the tridiagonal factors depend only on
// j, because dx and dz are uniform.
#include <mpi.h>

#include <vector>

#include "core/grid.hpp"

namespace salto {

class ZebraLineSmoother {
public:
  ZebraLineSmoother(const ChannelGrid& g, MPI_Comm comm);
  // Both colourings close around the periodic x and z only for even nx and nz.
  [[nodiscard]] static bool applies(const ChannelGrid& g) { return g.nx % 2 == 0 && g.nz % 2 == 0; }
  // z = M^-1 r, one sweep from z = 0; arrays in the PETSc row order (y fastest,
  // then x, then the local z planes). red_first: lines with i + k even first;
  // the sweep in the other order is its transpose, as a symmetric V-cycle needs.
  void apply(const double* r, double* z, bool red_first);

private:
  template <bool with_neighbours> void solve_lines(const double* r, double* z, int colour);
  void exchange_planes(const double* z);

  const ChannelGrid& g_;
  MPI_Comm comm_;
  // Per j: the x and z couplings (vol / dx^2, vol / dz^2) and the Thomas
  // factors of the line operator (diag, -vol/dy couplings).
  std::vector<double> couple_x_, couple_z_, lower_, inv_pivot_, upper_prime_;
  std::vector<double> below_, above_; // the planes k0 - 1 and k0 + nz_local
};

} // namespace salto
