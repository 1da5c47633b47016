#include "core/halo.hpp"

#include <algorithm>

namespace salto {

void exchange_with_neighbours(const double* to_down, const double* to_up, double* from_up,
                              double* from_down, int n, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    std::copy(to_down, to_down + n, from_up);
    std::copy(to_up, to_up + n, from_down);
    return;
  }
  const int up = (rank + 1) % size, down = (rank + size - 1) % size;
  MPI_Sendrecv(to_down, n, MPI_DOUBLE, down, 11, from_up, n, MPI_DOUBLE, up, 11, comm,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(to_up, n, MPI_DOUBLE, up, 12, from_down, n, MPI_DOUBLE, down, 12, comm,
               MPI_STATUS_IGNORE);
}

NeighbourBuffers exchange_with_neighbours(const std::vector<double>& to_down,
                                          const std::vector<double>& to_up, MPI_Comm comm) {
  // Lengths first (as doubles, exact far beyond any buffer size), then the data.
  const double sent[2] = {static_cast<double>(to_down.size()), static_cast<double>(to_up.size())};
  double up_n = 0.0, down_n = 0.0;
  exchange_with_neighbours(&sent[0], &sent[1], &up_n, &down_n, 1, comm);
  NeighbourBuffers in{std::vector<double>(static_cast<std::size_t>(up_n)),
                      std::vector<double>(static_cast<std::size_t>(down_n))};
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    in.from_up = to_down;
    in.from_down = to_up;
    return in;
  }
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const int up = (rank + 1) % size, down = (rank + size - 1) % size;
  MPI_Sendrecv(to_down.data(), static_cast<int>(to_down.size()), MPI_DOUBLE, down, 13,
               in.from_up.data(), static_cast<int>(in.from_up.size()), MPI_DOUBLE, up, 13, comm,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(to_up.data(), static_cast<int>(to_up.size()), MPI_DOUBLE, up, 14,
               in.from_down.data(), static_cast<int>(in.from_down.size()), MPI_DOUBLE, down, 14,
               comm, MPI_STATUS_IGNORE);
  return in;
}

void exchange_ghost_planes(double* plane0, std::ptrdiff_t plane, int nz_local, int g,
                           MPI_Comm comm) {
  // My bottom planes are the down neighbour's top ghosts, and the other way round.
  const auto n = static_cast<int>(plane * g); // g whole planes, contiguous
  exchange_with_neighbours(plane0, plane0 + plane * (nz_local - g), plane0 + plane * nz_local,
                           plane0 - plane * g, n, comm);
}

void exchange_z_planes(Field3& f, MPI_Comm comm, HaloMode mode) {
  const int nzl = f.nz_local(), g = f.ghosts_z();
  if (mode == HaloMode::Copy) {
    exchange_ghost_planes(f.plane(0), f.stride_z(), nzl, g, comm);
    return;
  }
  const auto n = static_cast<int>(f.stride_z() * g); // g whole planes, contiguous
  // Add: my low ghosts belong to the down neighbour's top planes, my high
  // ghosts to the up neighbour's bottom planes.
  std::vector<double> from_up(static_cast<std::size_t>(n)), from_down(static_cast<std::size_t>(n));
  exchange_with_neighbours(f.plane(-g), f.plane(nzl), from_up.data(), from_down.data(), n, comm);
  double* top = f.plane(nzl - g);
  double* bottom = f.plane(0);
  for (std::size_t q = 0; q < from_up.size(); ++q) {
    top[q] += from_up[q];
    bottom[q] += from_down[q];
  }
  std::fill(f.plane(-g), f.plane(0), 0.0);
  std::fill(f.plane(nzl), f.plane(nzl) + n, 0.0);
}

void fill_x_periodic(Field3& f) {
  const int nx = f.nx(), g = f.ghosts_z();
  for (int k = -g; k < f.nz_local() + g; ++k)
    for (int j = -1; j <= f.ny(); ++j) {
      f(-1, j, k) = f(nx - 1, j, k);
      f(nx, j, k) = f(0, j, k);
    }
}

void fold_x_periodic(Field3& f) {
  const int nx = f.nx();
  for (int k = 0; k < f.nz_local(); ++k)
    for (int j = -1; j <= f.ny(); ++j) {
      f(0, j, k) += f(nx, j, k);
      f(nx - 1, j, k) += f(-1, j, k);
      f(nx, j, k) = f(-1, j, k) = 0.0;
    }
}

} // namespace salto
