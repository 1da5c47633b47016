#include "core/halo.hpp"

namespace salto {

void fill_x_periodic(Field3& f) {
  const int nx = f.nx();
  for (int k = -1; k <= f.nz_local(); ++k)
    for (int j = -1; j <= f.ny(); ++j) {
      f(-1, j, k) = f(nx - 1, j, k);
      f(nx, j, k) = f(0, j, k);
    }
}

void exchange_z_planes(Field3& f, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int nzl = f.nz_local();
  const auto plane = static_cast<int>(f.stride_z());
  double* first = f.data() + f.index(-1, -1, 0);
  double* last = f.data() + f.index(-1, -1, nzl - 1);
  double* ghost_low = f.data() + f.index(-1, -1, -1);
  double* ghost_high = f.data() + f.index(-1, -1, nzl);
  if (size == 1) {
    std::copy(last, last + plane, ghost_low);
    std::copy(first, first + plane, ghost_high);
    return;
  }
  const int up = (rank + 1) % size;
  const int down = (rank + size - 1) % size;
  MPI_Sendrecv(last, plane, MPI_DOUBLE, up, 11, ghost_low, plane, MPI_DOUBLE, down, 11, comm,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(first, plane, MPI_DOUBLE, down, 12, ghost_high, plane, MPI_DOUBLE, up, 12, comm,
               MPI_STATUS_IGNORE);
}

} // namespace salto
