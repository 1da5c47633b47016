#pragma once
// Ghost layers in the periodic directions: x copies are local, z planes come
// from the neighbour slabs (periodic across the last and first rank).
#include <mpi.h>

#include <initializer_list>

#include "core/field.hpp"

namespace salto {

void fill_x_periodic(Field3& f);
void exchange_z_planes(Field3& f, MPI_Comm comm);
inline void exchange_halo(Field3& f, MPI_Comm comm) {
  fill_x_periodic(f);
  exchange_z_planes(f, comm);
}
inline void exchange_halo(std::initializer_list<Field3*> fields, MPI_Comm comm) {
  for (Field3* f : fields)
    exchange_halo(*f, comm);
}

} // namespace salto
