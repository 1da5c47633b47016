#pragma once
// The one neighbour exchange of the z-slab decomposition (periodic across the
// last and first rank), used by every field halo, every fold of deposited
// ghost values and the grain copies near slab faces. x is whole on every
// rank, so its ghosts are local copies.
#include <mpi.h>

#include <initializer_list>
#include <vector>

#include "core/field.hpp"

namespace salto {

// Copy: the ghosts take the neighbours' edge values. Add: values deposited in
// the ghosts are added to the neighbours' edge values (the adjoint of Copy,
// for scattering onto the grid) and the ghosts are cleared.
enum class HaloMode { Copy, Add };

// Sends n doubles down (to rank - 1) and n up (to rank + 1); receives the up
// neighbour's `to_down` into from_up and the down neighbour's `to_up` into
// from_down. On one rank each goes to itself.
void exchange_with_neighbours(const double* to_down, const double* to_up, double* from_up,
                              double* from_down, int n, MPI_Comm comm);
// The same for buffers whose lengths differ by rank (lengths sent first).
struct NeighbourBuffers {
  std::vector<double> from_up, from_down;
};
NeighbourBuffers exchange_with_neighbours(const std::vector<double>& to_down,
                                          const std::vector<double>& to_up, MPI_Comm comm);

// The g ghost planes on each side of a slab of nz_local contiguous planes of
// `plane` doubles each (plane0: the first interior plane) from the neighbours.
void exchange_ghost_planes(double* plane0, std::ptrdiff_t plane, int nz_local, int g,
                           MPI_Comm comm);
// All f.ghosts_z() planes on each side.
void exchange_z_planes(Field3& f, MPI_Comm comm, HaloMode mode = HaloMode::Copy);
void fill_x_periodic(Field3& f);
void fold_x_periodic(Field3& f); // Add mode in x: ghost columns onto their images

inline void exchange_halo(Field3& f, MPI_Comm comm, HaloMode mode = HaloMode::Copy) {
  if (mode == HaloMode::Copy) {
    fill_x_periodic(f);
    exchange_z_planes(f, comm, mode);
  } else {
    exchange_z_planes(f, comm, mode);
    fold_x_periodic(f);
  }
}
inline void exchange_halo(std::initializer_list<Field3*> fields, MPI_Comm comm) {
  for (Field3* f : fields)
    exchange_halo(*f, comm);
}

} // namespace salto
