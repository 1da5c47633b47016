#pragma once
// The channel grid in channel units (half-height h = 1): x in [0, lx) and
// z in [0, lz) periodic and uniform, y in [0, 2] stretched toward both walls
// with a tanh map; and its z-slab decomposition over MPI ranks.
#include <vector>

namespace salto {

struct GridSpec {
  int nx = 32, ny = 32, nz = 32;
  double lx = 6.283185307179586, lz = 3.141592653589793;
  double stretching = 0.0; // tanh parameter gamma; 0 gives a uniform y grid
  [[nodiscard]] double cells() const {
    return static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz);
  }
};

// Solves for the tanh parameter that puts the first face at dy1 (channel units).
double stretching_for_first_cell(int ny, double dy1);

class ChannelGrid {
public:
  ChannelGrid(const GridSpec& spec, int rank, int nranks);

  int nx, ny, nz;
  double lx, lz, dx, dz;
  double stretching;
  // y_face[j], j = 0..ny; y_centre[j], j = -1..ny stored at [j+1] (ghosts mirrored
  // about the walls); dy_c[j] = y_face[j+1] - y_face[j] for j = -1..ny at [j+1];
  // dy_f[j] = y_centre[j] - y_centre[j-1] for j = 0..ny (wall values = dy_c of
  // the wall cell, the mirrored-ghost distance).
  std::vector<double> y_face, y_centre_, dy_c_, dy_f;

  [[nodiscard]] double yc(int j) const { return y_centre_[j + 1]; }
  [[nodiscard]] double dyc(int j) const { return dy_c_[j + 1]; }
  [[nodiscard]] double dyf(int j) const { return dy_f[j]; }

  // z-slab owned by this rank: global k in [k0, k0 + nz_local) (split_evenly).
  int rank, nranks, k0, nz_local;
  std::vector<int> slab_sizes, slab_starts;

  [[nodiscard]] double x_face(int i) const { return i * dx; }
  [[nodiscard]] double x_centre(int i) const { return (i + 0.5) * dx; }
  [[nodiscard]] double z_face(int k_local) const { return (k0 + k_local) * dz; }
  [[nodiscard]] double z_centre(int k_local) const { return (k0 + k_local + 0.5) * dz; }
  [[nodiscard]] double cell_volume(int j) const { return dx * dyc(j) * dz; }
  [[nodiscard]] long long cells() const { return static_cast<long long>(nx) * ny * nz; }
};

// n items over `parts` ranks, the first n % parts one larger: sizes and starts.
void split_evenly(int n, int parts, std::vector<int>& sizes, std::vector<int>& starts);

} // namespace salto
