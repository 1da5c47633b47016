#pragma once
// The multigrid's transfers between two levels, matrix-free: cell-centred
// linear interpolation in x and z (ratio 1 or 2 in each; periodic), the
// identity in y, and its transpose as the restriction: the products of
// assemble_interpolation's matrix and of its transpose, in a third of the
// bytes (the weights are 3/4 and 1/4 in each direction, not stored).
#include <mpi.h>

#include <vector>

#include "core/grid.hpp"
#include "flow/pressure_multigrid.hpp"

namespace salto {

class PressureTransfer {
public:
  PressureTransfer(const ChannelGrid& g, const PressureLevel& fine, const PressureLevel& coarse,
                   MPI_Comm comm);
  // Ratios 1 or 2, the coarse planes the fine ones divided on every rank; the
  // caller checks that every rank owns a plane of both levels.
  [[nodiscard]] static bool applies(const PressureLevel& coarse) {
    return coarse.aligned && coarse.rx <= 2 && coarse.rz <= 2;
  }
  // fine += P coarse (arrays in the levels' row order, y fastest).
  void interpolate_add(const double* coarse, double* fine);
  // coarse = P^T fine.
  void restrict_to(const double* fine, double* coarse);

private:
  PressureLevel fine_, coarse_;
  int ny_;
  MPI_Comm comm_;
  std::vector<double> coarse_below_, coarse_above_, fine_below_, fine_above_;
};

} // namespace salto
