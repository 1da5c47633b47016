#include "core/grid.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace salto {

namespace {
double tanh_face(int j, int ny, double gamma) {
  const double s = 2.0 * j / ny - 1.0;
  if (gamma <= 0.0) return 1.0 + s;
  return 1.0 + std::tanh(gamma * s) / std::tanh(gamma);
}
} // namespace

double stretching_for_first_cell(int ny, double dy1) {
  const double uniform = 2.0 / ny;
  if (dy1 >= uniform) return 0.0;
  // First-cell height decreases monotonically with gamma: bisection.
  double lo = 1e-8, hi = 20.0;
  if (tanh_face(1, ny, hi) > dy1)
    throw InputError("first-cell height " + std::to_string(dy1) +
                     " is too small to reach with a tanh grid of ny = " + std::to_string(ny));
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (tanh_face(1, ny, mid) > dy1)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

ChannelGrid::ChannelGrid(const GridSpec& spec, int rank_in, int nranks_in)
    : nx(spec.nx), ny(spec.ny), nz(spec.nz), lx(spec.lx), lz(spec.lz), dx(spec.lx / spec.nx),
      dz(spec.lz / spec.nz), stretching(spec.stretching), rank(rank_in), nranks(nranks_in) {
  if (nz < nranks)
    throw InputError("flow.grid.nz = " + std::to_string(nz) + " is smaller than the " +
                     std::to_string(nranks) + " MPI ranks (each rank needs a z-plane)");
  y_face.resize(ny + 1);
  for (int j = 0; j <= ny; ++j)
    y_face[j] = tanh_face(j, ny, stretching);
  y_face[0] = 0.0;
  y_face[ny] = 2.0;
  y_centre_.resize(ny + 2);
  dy_c_.resize(ny + 2);
  for (int j = 0; j < ny; ++j) {
    y_centre_[j + 1] = 0.5 * (y_face[j] + y_face[j + 1]);
    dy_c_[j + 1] = y_face[j + 1] - y_face[j];
  }
  // Ghost cells mirror the wall cells.
  y_centre_[0] = -y_centre_[1];
  y_centre_[ny + 1] = 4.0 - y_centre_[ny];
  dy_c_[0] = dy_c_[1];
  dy_c_[ny + 1] = dy_c_[ny];
  dy_f.resize(ny + 1);
  for (int j = 0; j <= ny; ++j)
    dy_f[j] = y_centre_[j + 1] - y_centre_[j];

  split_evenly(nz, nranks, slab_sizes, slab_starts);
  k0 = slab_starts[rank];
  nz_local = slab_sizes[rank];
}

void split_evenly(int n, int parts, std::vector<int>& sizes, std::vector<int>& starts) {
  sizes.resize(parts);
  starts.resize(parts);
  for (int r = 0, start = 0; r < parts; ++r) {
    sizes[r] = n / parts + (r < n % parts ? 1 : 0);
    starts[r] = start;
    start += sizes[r];
  }
}

} // namespace salto
