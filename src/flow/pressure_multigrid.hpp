#pragma once
// The levels of the geometric multigrid that preconditions the PETSc pressure
// solve (PCMG). The wall-normal direction is never coarsened: next to the walls
// a cell is up to 300 times thinner than it is wide, so y couples far more
// strongly than x or z, and a point smoother would leave the error smooth in x
// and z but rough in y. Every level keeps whole y lines, numbered y fastest, so
// the ILU(0) smoother solves each line's tridiagonal part exactly (the job of
// line relaxation in semi-coarsening multigrid). x and z are coarsened by 2, 3
// or 5, the finer direction first; each level's operator is the 7-point L
// rediscretised there, not a Galerkin product (whose 5 x 5 x-z stencil would
// cost more than the coarse level saves).
#include <mpi.h>
#include <petscmat.h>

#include <vector>

#include "core/grid.hpp"
#include "flow/petsc_handle.hpp"

namespace salto {

struct PressureLevel {
  int nx = 0, nz = 0;        // cells in x and z; y keeps the fine grid's ny
  int rx = 1, rz = 1;        // coarsening ratio from the next finer level
  double dx = 0.0, dz = 0.0; // channel units
  int k0 = 0, nz_local = 0;  // z planes owned by this rank
  // Every rank's planes are the finer level's divided by rz (or the same):
  // the transfers then need only the neighbouring ranks' boundary planes.
  bool aligned = true;
};

// The z planes next to this rank's slab of a level's array (rows y fastest, a
// plane of nx * ny values): below gets plane k0 - 1, above plane k0 + nz_local,
// periodic, from the neighbouring ranks. Every rank must own a plane.
// The exchange itself is core's exchange_with_neighbours.
void exchange_neighbour_planes(const double* data, const PressureLevel& level, int ny,
                               MPI_Comm comm, double* below, double* above);

// Finest first. Coarsening stops when a level has at most min_columns y lines
// or neither x nor z has a factor 2, 3 or 5 left.
std::vector<PressureLevel> pressure_levels(const ChannelGrid& g, int min_columns = 16);

// Row (and column) of cell (i, j, k) on a level: y fastest, then x, then z.
inline PetscInt level_index(const ChannelGrid& g, const PressureLevel& lv, int i, int j, int k) {
  return (static_cast<PetscInt>(k) * lv.nx + i) * g.ny + j;
}

// -vol L on a level, symmetric positive semi-definite (rows scaled by the cell
// volume). With pin, cell 0's row and column keep only the diagonal: the
// matrix is then nonsingular and, for a right-hand side of zero sum, gives the
// solution whose cell 0 is zero.
PetscHandle<Mat, MatDestroy>
assemble_pressure_operator(const ChannelGrid& g, const PressureLevel& lv, MPI_Comm comm, bool pin);

// Cell-centred linear interpolation along one direction from cells coarser by
// ratio: fine cell f takes 1 - w_hi of coarse cell lo and w_hi of lo + 1 (lo not
// wrapped: -1 and n are the periodic neighbours; ratio 1 gives f itself).
struct LinearWeights {
  int lo;
  double w_hi;
};
LinearWeights linear_weights(int f, int ratio);

// Cell-centred linear interpolation in x and z (periodic) from coarse to fine,
// the identity in y. Its transpose restricts: each coarse cell sums rx * rz
// fine residuals' worth, as its volume asks.
PetscHandle<Mat, MatDestroy> assemble_interpolation(const ChannelGrid& g, const PressureLevel& fine,
                                                    const PressureLevel& coarse, MPI_Comm comm);

} // namespace salto
