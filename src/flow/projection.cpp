#include "flow/projection.hpp"

#include <algorithm>
#include <cmath>

#include "core/mpi_comm.hpp"

namespace salto {

void divergence(const ChannelGrid& g, const FlowState& s, double scale, Field3& out) {
  const double idx = scale / g.dx, idz = scale / g.dz;
  const auto sy = s.u.stride_y(), sz = s.u.stride_z();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const auto o = s.u.index(0, j, k);
      const double* u = s.u.data() + o;
      const double* v = s.v.data() + o;
      const double* w = s.w.data() + o;
      double* d = out.data() + o;
      const double idy = scale / g.dyc(j);
      for (int i = 0; i < g.nx; ++i)
        d[i] = (u[i + 1] - u[i]) * idx + (v[i + sy] - v[i]) * idy + (w[i + sz] - w[i]) * idz;
    }
}

void subtract_gradient(const ChannelGrid& g, const Field3& phi, double dt, FlowState& s) {
  const double cx = dt / g.dx, cz = dt / g.dz;
  const auto sy = phi.stride_y(), sz = phi.stride_z();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const auto o = phi.index(0, j, k);
      const double* p = phi.data() + o;
      double* u = s.u.data() + o;
      double* v = s.v.data() + o;
      double* w = s.w.data() + o;
      for (int i = 0; i < g.nx; ++i) {
        u[i] -= cx * (p[i] - p[i - 1]);
        w[i] -= cz * (p[i] - p[i - sz]);
      }
      if (j == 0) continue;
      const double cy = dt / g.dyf(j);
      for (int i = 0; i < g.nx; ++i)
        v[i] -= cy * (p[i] - p[i - sy]);
    }
}

double max_abs_divergence(const ChannelGrid& g, const FlowState& s, MPI_Comm comm) {
  Field3 d(g.nx, g.ny, g.nz_local);
  divergence(g, s, 1.0, d);
  return max_abs_interior(g, d, comm);
}

double max_abs_interior(const ChannelGrid& g, const Field3& f, MPI_Comm comm) {
  double m = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        m = std::max(m, std::abs(f(i, j, k)));
  return Comm(comm).max(m);
}

} // namespace salto
