#pragma once
// Trilinear transfer of a velocity component stored on another structured
// channel grid (uniform and periodic in x and z, any wall-normal points) onto
// this grid's points: carrying a checkpoint to another grid, reading an
// OpenFOAM field.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace salto {

// Where a coordinate falls between two points of a line: the lower point,
// the upper one and the weight of the upper.
struct Bracket {
  int lo = 0, hi = 0;
  double w = 0.0;
};

// A periodic uniform line of n points at (i + offset) * spacing.
inline Bracket periodic_bracket(double x, double spacing, double offset, int n) {
  const double s = x / spacing - offset;
  const double lower = std::floor(s);
  Bracket b;
  b.w = s - lower;
  b.lo = ((static_cast<int>(lower) % n) + n) % n;
  b.hi = (b.lo + 1) % n;
  return b;
}

// A line given by its increasing coordinates; outside it, the end value.
inline Bracket line_bracket(double y, const std::vector<double>& ys) {
  const auto it = std::upper_bound(ys.begin(), ys.end(), y);
  Bracket b;
  if (it == ys.begin()) return b;
  if (it == ys.end()) {
    b.lo = b.hi = static_cast<int>(ys.size()) - 1;
    return b;
  }
  b.hi = static_cast<int>(it - ys.begin());
  b.lo = b.hi - 1;
  b.w = (y - ys[b.lo]) / (ys[b.hi] - ys[b.lo]);
  return b;
}

// One component on the source grid, values [k][row][i]: nx x rows x nz points
// at x = (i + x_offset) dx, y = y[row], z = (k + z_offset) dz.
struct SourceComponent {
  int nx = 0, nz = 0;
  double dx = 1.0, dz = 1.0;
  double x_offset = 0.0, z_offset = 0.0; // in cells: 0 at faces, 0.5 at centres
  std::vector<double> y;
  std::vector<double> values;

  [[nodiscard]] double at(int i, int row, int k) const {
    return values[(static_cast<std::size_t>(k) * y.size() + row) * nx + i];
  }
  [[nodiscard]] double sample(double x, double yy, double z) const {
    const Bracket bx = periodic_bracket(x, dx, x_offset, nx);
    const Bracket bz = periodic_bracket(z, dz, z_offset, nz);
    const Bracket by = line_bracket(yy, y);
    double result = 0.0;
    for (const auto& [kk, wz] : {std::pair{bz.lo, 1.0 - bz.w}, std::pair{bz.hi, bz.w}})
      for (const auto& [jj, wy] : {std::pair{by.lo, 1.0 - by.w}, std::pair{by.hi, by.w}})
        result += wz * wy * ((1.0 - bx.w) * at(bx.lo, jj, kk) + bx.w * at(bx.hi, jj, kk));
    return result;
  }
};

// A component at ny wall-normal centres (raw [k][j][i]) with rows added at
// the walls y_bottom and y_top: zero at a no-slip wall, the nearest row's
// value at a free-slip one (or for a wall-parallel component there).
inline SourceComponent with_wall_rows(const std::vector<double>& raw, int nx, int nz,
                                      const std::vector<double>& y_centres, double y_bottom,
                                      double y_top, bool zero_bottom, bool zero_top) {
  const int ny = static_cast<int>(y_centres.size());
  SourceComponent c;
  c.nx = nx;
  c.nz = nz;
  c.y.reserve(ny + 2);
  c.y.push_back(y_bottom);
  c.y.insert(c.y.end(), y_centres.begin(), y_centres.end());
  c.y.push_back(y_top);
  const std::size_t rows = c.y.size();
  c.values.assign(static_cast<std::size_t>(nz) * rows * nx, 0.0);
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      auto source = [&](int j) { return raw[(static_cast<std::size_t>(k) * ny + j) * nx + i]; };
      auto target = [&](std::size_t row) -> double& {
        return c.values[(static_cast<std::size_t>(k) * rows + row) * nx + i];
      };
      for (int j = 0; j < ny; ++j)
        target(j + 1) = source(j);
      target(0) = zero_bottom ? 0.0 : source(0);
      target(rows - 1) = zero_top ? 0.0 : source(ny - 1);
    }
  return c;
}

} // namespace salto
