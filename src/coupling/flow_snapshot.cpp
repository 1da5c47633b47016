#include "coupling/flow_snapshot.hpp"

#include "core/halo.hpp"

#include <algorithm>

namespace salto {

FlowSnapshot::FlowSnapshot(const ChannelGrid& g)
    : u(g.nx, g.ny, g.nz_local, kVelocityGhosts), v(g.nx, g.ny, g.nz_local, kVelocityGhosts),
      w(g.nx, g.ny, g.nz_local, kVelocityGhosts) {}

namespace {
// The slab's planes (x and y ghosts included) into the wider field, whose z
// ghosts then come from the neighbours.
void widen(const Field3& from, Field3& wide, MPI_Comm comm) {
  const auto plane = static_cast<std::size_t>(from.stride_z());
  for (int k = 0; k < from.nz_local(); ++k)
    std::copy(from.plane(k), from.plane(k) + plane, wide.plane(k));
  exchange_z_planes(wide, comm);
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
        uc(i, j, k) = 0.5 * (u(i, j, k) + u(i + 1, j, k));
        wc(i, j, k) = 0.5 * (w(i, j, k) + w(i, j, k + 1));
        // v is odd about each wall: the ghost centre mirrors the first one.
        if (j >= 0 && j < ny) vc(i, j, k) = 0.5 * (v(i, j, k) + v(i, j + 1, k));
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
