#include "flow/state_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace salto {

namespace {

// Where x falls between two points of a periodic uniform line of n points
// at (i + offset) * spacing: the lower point and the weight of the upper.
struct Bracket {
  int lo = 0, hi = 0;
  double w = 0.0;
};

Bracket periodic_bracket(double x, double spacing, double offset, int n) {
  const double s = x / spacing - offset;
  const double lower = std::floor(s);
  Bracket b;
  b.w = s - lower;
  b.lo = ((static_cast<int>(lower) % n) + n) % n;
  b.hi = (b.lo + 1) % n;
  return b;
}

// The same on a wall-normal line given by its (increasing) coordinates.
Bracket line_bracket(double y, const std::vector<double>& ys) {
  const auto it = std::upper_bound(ys.begin(), ys.end(), y);
  Bracket b;
  if (it == ys.begin()) return b; // below the first point: its value
  if (it == ys.end()) {
    b.lo = b.hi = static_cast<int>(ys.size()) - 1;
    return b;
  }
  b.hi = static_cast<int>(it - ys.begin());
  b.lo = b.hi - 1;
  b.w = (y - ys[b.lo]) / (ys[b.hi] - ys[b.lo]);
  return b;
}

// One velocity component of the source checkpoint, stored [z][y][x], with the
// wall-normal coordinates of its rows; rows added at the walls for u and w.
struct SourceComponent {
  int nx = 0, nz = 0;
  double x_offset = 0.0, z_offset = 0.0; // in cells: 0 at faces, 0.5 at centres
  std::vector<double> y;                 // row coordinates, walls included where added
  std::vector<double> values;            // [k][row][i]

  [[nodiscard]] double at(int i, int row, int k) const {
    return values[(static_cast<std::size_t>(k) * y.size() + row) * nx + i];
  }
  [[nodiscard]] double sample(double x, double yy, double z, double dx, double dz) const {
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

// Adds wall rows to a cell-centred component: zero at a no-slip wall, the
// nearest row's value at a free-slip one.
SourceComponent with_wall_rows(const std::vector<double>& raw, int nx, int ny, int nz,
                               const std::vector<double>& y_face, bool no_slip_bottom,
                               bool no_slip_top) {
  SourceComponent c;
  c.nx = nx;
  c.nz = nz;
  c.y.push_back(y_face.front());
  for (int j = 0; j < ny; ++j)
    c.y.push_back(0.5 * (y_face[j] + y_face[j + 1]));
  c.y.push_back(y_face.back());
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
      target(0) = no_slip_bottom ? 0.0 : source(0);
      target(rows - 1) = no_slip_top ? 0.0 : source(ny - 1);
    }
  return c;
}

} // namespace

void interpolate_checkpoint(const std::string& path, ChannelFlow& flow) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": checkpoint not found");
  const ChannelGrid& g = flow.grid();
  FlowState& s = flow.state();
  H5File f(path, H5File::Mode::Read, flow.comm());
  for (const char* name : {"grid_dims", "grid_y_face", "u", "v", "w", "time", "dpdx_drive"})
    if (!f.has(name))
      throw InputError(path + ": not a salto checkpoint (no '" + std::string(name) + "')");
  const auto dims = f.read_array("grid_dims");
  if (dims.size() != 5) throw InputError(path + ": grid_dims is not (nx, ny, nz, lx, lz)");
  const int nx = static_cast<int>(dims[0]), ny = static_cast<int>(dims[1]),
            nz = static_cast<int>(dims[2]);
  if (std::abs(dims[3] - g.lx) > 1e-9 * g.lx || std::abs(dims[4] - g.lz) > 1e-9 * g.lz)
    throw InputError(path + ": checkpoint box is " + short_number(dims[3]) + " x " +
                     short_number(dims[4]) + " h, the case's " + short_number(g.lx) + " x " +
                     short_number(g.lz) +
                     " h: a state is carried onto another grid of the "
                     "same box only");
  const auto y_face = f.read_array("grid_y_face");
  if (static_cast<int>(y_face.size()) != ny + 1 || nx < 2 || nz < 2 ||
      std::abs(y_face.front() - g.y_face.front()) > 1e-9 ||
      std::abs(y_face.back() - g.y_face.back()) > 1e-9)
    throw InputError(path + ": checkpoint wall-normal grid does not span the case's channel");
  const auto read = [&](const char* name, int rows) {
    auto values = f.read_array(name);
    if (values.size() != static_cast<std::size_t>(nz) * rows * nx)
      throw InputError(path + ": dataset '" + std::string(name) + "' does not match grid_dims");
    return values;
  };
  const bool no_slip_bottom = flow.params().bottom == WallCondition::NoSlip;
  const bool no_slip_top = flow.params().top == WallCondition::NoSlip;
  SourceComponent u =
      with_wall_rows(read("u", ny), nx, ny, nz, y_face, no_slip_bottom, no_slip_top);
  SourceComponent w =
      with_wall_rows(read("w", ny), nx, ny, nz, y_face, no_slip_bottom, no_slip_top);
  u.z_offset = 0.5;
  w.x_offset = 0.5;
  SourceComponent v;
  v.nx = nx;
  v.nz = nz;
  v.x_offset = v.z_offset = 0.5;
  v.y = y_face;
  v.values = read("v", ny + 1);
  const double dx = g.lx / nx, dz = g.lz / nz;

  s.u.fill(0.0);
  s.v.fill(0.0);
  s.w.fill(0.0);
  s.p.fill(0.0);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j <= g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (j < g.ny) {
          s.u(i, j, k) = u.sample(g.x_face(i), g.yc(j), g.z_centre(k), dx, dz);
          s.w(i, j, k) = w.sample(g.x_centre(i), g.yc(j), g.z_face(k), dx, dz);
        }
        s.v(i, j, k) = v.sample(g.x_centre(i), g.y_face[j], g.z_centre(k), dx, dz);
      }
  flow.project();
  // The projection's pressure and drive shift belong to no step: the drive is
  // the developed flow's.
  s.p.fill(0.0);
  s.time = f.read_scalar("time");
  s.step = 0;
  s.dpdx_drive = f.read_scalar("dpdx_drive");
  flow.apply_boundary_conditions();
}

} // namespace salto
