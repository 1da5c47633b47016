#include "coupling/flow_snapshot.hpp"

#include "core/halo.hpp"

#include <algorithm>

namespace salto {

FlowSnapshot::FlowSnapshot(const ChannelGrid& g)
    : u(g.nx, g.ny, g.nz_local + 2), v(g.nx, g.ny, g.nz_local + 2), w(g.nx, g.ny, g.nz_local + 2) {}

namespace {
// Copies planes -1..nzl of `from` into `wide` (offset by one plane), then
// fetches the second ghost planes: the down neighbour's plane nzl-2 becomes
// plane -2, the up neighbour's plane 1 becomes plane nzl+1.
void widen(const Field3& from, Field3& wide, MPI_Comm comm) {
  const int nzl = from.nz_local();
  const auto plane = static_cast<std::size_t>(from.stride_z());
  for (int k = -1; k <= nzl; ++k)
    std::copy(from.data() + from.index(-1, -1, k), from.data() + from.index(-1, -1, k) + plane,
              wide.data() + wide.index(-1, -1, k + 1));
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const double* second_top = from.data() + from.index(-1, -1, nzl - 2);
  const double* second_bottom = from.data() + from.index(-1, -1, 1);
  double* low = wide.data() + wide.index(-1, -1, -1);       // plane -2
  double* high = wide.data() + wide.index(-1, -1, nzl + 2); // plane nzl+1
  const int n = static_cast<int>(plane);
  if (size == 1) {
    std::copy(second_top, second_top + plane, low);
    std::copy(second_bottom, second_bottom + plane, high);
    return;
  }
  const int up = (rank + 1) % size, down = (rank + size - 1) % size;
  MPI_Sendrecv(second_top, n, MPI_DOUBLE, up, 31, low, n, MPI_DOUBLE, down, 31, comm,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(second_bottom, n, MPI_DOUBLE, down, 32, high, n, MPI_DOUBLE, up, 32, comm,
               MPI_STATUS_IGNORE);
}
} // namespace

void FlowSnapshot::capture(const FlowState& s, const ChannelGrid& g, const SampleNeeds& needs,
                           MPI_Comm comm) {
  widen(s.u, u, comm);
  widen(s.v, v, comm);
  widen(s.w, w, comm);
  time = s.time;
  compute_derived(g, needs, comm);
}

void FlowSnapshot::compute_derived(const ChannelGrid& g, const SampleNeeds& needs, MPI_Comm comm) {
  if (!needs.vorticity && !needs.dudt) return;
  const int nx = g.nx, ny = g.ny, nzl = g.nz_local;
  // Velocity at cell centres, ghosts included (y ghosts mirror the wall values).
  Field3 uc(nx, ny, nzl), vc(nx, ny, nzl), wc(nx, ny, nzl);
  for (int k = 0; k < nzl; ++k)
    for (int j = -1; j <= ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int q = k + kExtraPlanes; // storage plane of k in the widened velocity
        uc(i, j, k) = 0.5 * (u(i, j, q) + u(i + 1, j, q));
        wc(i, j, k) = 0.5 * (w(i, j, q) + w(i, j, q + 1));
        // v is odd about each wall: the ghost centre mirrors the first one.
        if (j >= 0 && j < ny) vc(i, j, k) = 0.5 * (v(i, j, q) + v(i, j + 1, q));
      }
  for (int k = 0; k < nzl; ++k)
    for (int i = 0; i < nx; ++i) {
      vc(i, -1, k) = -vc(i, 0, k);
      vc(i, ny, k) = -vc(i, ny - 1, k);
    }
  exchange_halo({&uc, &vc, &wc}, comm);
  auto ddx = [&](const Field3& f, int i, int j, int k) {
    return (f(i + 1, j, k) - f(i - 1, j, k)) / (2.0 * g.dx);
  };
  auto ddz = [&](const Field3& f, int i, int j, int k) {
    return (f(i, j, k + 1) - f(i, j, k - 1)) / (2.0 * g.dz);
  };
  auto ddy = [&](const Field3& f, int i, int j, int k) {
    return (f(i, j + 1, k) - f(i, j - 1, k)) / (g.yc(j + 1) - g.yc(j - 1));
  };
  if (needs.vorticity) {
    wx = Field3(nx, ny, nzl), wy = Field3(nx, ny, nzl), wz = Field3(nx, ny, nzl);
  }
  if (needs.dudt) {
    cx = Field3(nx, ny, nzl), cy = Field3(nx, ny, nzl), cz = Field3(nx, ny, nzl);
  }
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double dudy = ddy(uc, i, j, k), dudz = ddz(uc, i, j, k), dudx = ddx(uc, i, j, k);
        const double dvdx = ddx(vc, i, j, k), dvdz = ddz(vc, i, j, k), dvdy = ddy(vc, i, j, k);
        const double dwdx = ddx(wc, i, j, k), dwdy = ddy(wc, i, j, k), dwdz = ddz(wc, i, j, k);
        if (needs.vorticity) {
          wx(i, j, k) = dwdy - dvdz;
          wy(i, j, k) = dudz - dwdx;
          wz(i, j, k) = dvdx - dudy;
        }
        if (needs.dudt) {
          const double a = uc(i, j, k), b = vc(i, j, k), c = wc(i, j, k);
          cx(i, j, k) = a * dudx + b * dudy + c * dudz;
          cy(i, j, k) = a * dvdx + b * dvdy + c * dvdz;
          cz(i, j, k) = a * dwdx + b * dwdy + c * dwdz;
        }
      }
  // Ghosts: periodic in x and z; linear extrapolation to the wall ghosts in y.
  for (Field3* f : {&wx, &wy, &wz, &cx, &cy, &cz}) {
    if (f->size() == 0) continue;
    for (int k = 0; k < nzl; ++k)
      for (int i = 0; i < nx; ++i) {
        (*f)(i, -1, k) = 2.0 * (*f)(i, 0, k) - (*f)(i, 1, k);
        (*f)(i, ny, k) = 2.0 * (*f)(i, ny - 1, k) - (*f)(i, ny - 2, k);
      }
    exchange_halo(*f, comm);
  }
}

} // namespace salto
