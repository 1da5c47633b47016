#include "coupling/flow_snapshot.hpp"

#include "core/halo.hpp"

#include <algorithm>

namespace salto {

FlowSnapshot::FlowSnapshot(const ChannelGrid& g)
    : velocity(g.nx, g.ny, g.nz_local, kVelocityGhosts) {}

namespace {
// The ghost planes of records from the neighbour ranks (periodic in z).
template <int N> void exchange_record_planes(NodeRecords<N>& r, MPI_Comm comm) {
  const int nzl = r.nz_local(), g = r.ghosts_z();
  const auto n = static_cast<int>(r.stride_z() * g); // g whole planes, contiguous
  exchange_with_neighbours(r.plane(0), r.plane(nzl - g), r.plane(nzl), r.plane(-g), n, comm);
}
} // namespace

void FlowSnapshot::capture(const FlowState& s, const ChannelGrid& g, const SampleNeeds& needs,
                           MPI_Comm comm) {
  // The slab's planes (x and y ghosts included); the z ghosts come from the neighbours.
  const Field3* parts[3] = {&s.u, &s.v, &s.w};
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = -1; j <= g.ny; ++j) {
      double* to = velocity.at(-1, j, k);
      const double* from[3];
      for (int q = 0; q < 3; ++q)
        from[q] = parts[q]->data() + parts[q]->index(-1, j, k);
      for (int i = 0; i < g.nx + 2; ++i, to += 3) {
        to[0] = from[0][i];
        to[1] = from[1][i];
        to[2] = from[2][i];
      }
    }
  exchange_record_planes(velocity, comm);
  time = s.time;
  compute_derived(g, needs, comm);
}

void FlowSnapshot::compute_derived(const ChannelGrid& g, const SampleNeeds& needs, MPI_Comm comm) {
  if (!needs.vorticity && !needs.dudt) return;
  const int nx = g.nx, ny = g.ny, nzl = g.nz_local;
  if (derived.empty()) derived = NodeRecords<6>(nx, ny, nzl, 1);
  // Velocity at cell centres, x periodic (wrapped: the centre of ghost cell nx
  // needs a face the records do not hold), z from the two ghost planes, y with
  // the wall ghosts (v is odd about each wall: its ghost centre mirrors the first).
  auto centred = [&](int i, int j, int k, double c[3]) {
    i = (i + nx) % nx;
    const double* n = velocity.at(i, j, k);
    c[0] = 0.5 * (n[0] + velocity.at(i + 1, j, k)[0]);
    c[2] = 0.5 * (n[2] + velocity.at(i, j, k + 1)[2]);
    if (j < 0)
      c[1] = -0.5 * (velocity.at(i, 0, k)[1] + velocity.at(i, 1, k)[1]);
    else if (j >= ny)
      c[1] = -0.5 * (velocity.at(i, ny - 1, k)[1] + velocity.at(i, ny, k)[1]);
    else
      c[1] = 0.5 * (n[1] + velocity.at(i, j + 1, k)[1]);
  };
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double c[3], xm[3], xp[3], ym[3], yp[3], zm[3], zp[3];
        centred(i, j, k, c);
        centred(i - 1, j, k, xm);
        centred(i + 1, j, k, xp);
        centred(i, j - 1, k, ym);
        centred(i, j + 1, k, yp);
        centred(i, j, k - 1, zm);
        centred(i, j, k + 1, zp);
        double ddx[3], ddy[3], ddz[3];
        for (int q = 0; q < 3; ++q) {
          ddx[q] = (xp[q] - xm[q]) / (2.0 * g.dx);
          ddy[q] = (yp[q] - ym[q]) / (g.yc(j + 1) - g.yc(j - 1));
          ddz[q] = (zp[q] - zm[q]) / (2.0 * g.dz);
        }
        double* d = derived.at(i, j, k);
        if (needs.vorticity) {
          d[0] = ddy[2] - ddz[1];
          d[1] = ddz[0] - ddx[2];
          d[2] = ddx[1] - ddy[0];
        }
        if (needs.dudt)
          for (int q = 0; q < 3; ++q)
            d[3 + q] = c[0] * ddx[q] + c[1] * ddy[q] + c[2] * ddz[q];
      }
  // Ghosts: linear extrapolation to the wall ghosts in y; periodic in x and z.
  for (int k = 0; k < nzl; ++k) {
    for (int i = 0; i < nx; ++i)
      for (int q = 0; q < 6; ++q) {
        derived.at(i, -1, k)[q] = 2.0 * derived.at(i, 0, k)[q] - derived.at(i, 1, k)[q];
        derived.at(i, ny, k)[q] = 2.0 * derived.at(i, ny - 1, k)[q] - derived.at(i, ny - 2, k)[q];
      }
    for (int j = -1; j <= ny; ++j)
      for (int q = 0; q < 6; ++q) {
        derived.at(-1, j, k)[q] = derived.at(nx - 1, j, k)[q];
        derived.at(nx, j, k)[q] = derived.at(0, j, k)[q];
      }
  }
  exchange_record_planes(derived, comm);
}

} // namespace salto
