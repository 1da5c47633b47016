#include "flow/state_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "flow/grid_transfer.hpp"

namespace salto {

namespace {

// A checkpoint's velocity as trilinear sources on its own grid, with wall rows
// where the case's walls are no-slip.
struct StoredVelocity {
  SourceComponent u, v, w;
};

// Reads the checkpoint `path`'s velocity; refuses a file that is not one, or
// whose grid does not span the case's box.
StoredVelocity read_stored_velocity(const std::string& path, H5File& f, const ChannelFlow& flow) {
  const ChannelGrid& g = flow.grid();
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
  std::vector<double> y_centres(ny);
  for (int j = 0; j < ny; ++j)
    y_centres[j] = 0.5 * (y_face[j] + y_face[j + 1]);
  StoredVelocity s;
  s.u = with_wall_rows(read("u", ny), nx, nz, y_centres, y_face.front(), y_face.back(),
                       no_slip_bottom, no_slip_top);
  s.w = with_wall_rows(read("w", ny), nx, nz, y_centres, y_face.front(), y_face.back(),
                       no_slip_bottom, no_slip_top);
  s.u.z_offset = 0.5;
  s.w.x_offset = 0.5;
  s.v.nx = nx;
  s.v.nz = nz;
  s.v.x_offset = s.v.z_offset = 0.5;
  s.v.y = y_face;
  s.v.values = read("v", ny + 1);
  for (SourceComponent* c : {&s.u, &s.v, &s.w}) {
    c->dx = g.lx / nx;
    c->dz = g.lz / nz;
  }
  return s;
}

} // namespace

void interpolate_checkpoint(const std::string& path, ChannelFlow& flow) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": checkpoint not found");
  const ChannelGrid& g = flow.grid();
  FlowState& s = flow.state();
  H5File f(path, H5File::Mode::Read, flow.comm());
  const StoredVelocity stored = read_stored_velocity(path, f, flow);
  s.u.fill(0.0);
  s.v.fill(0.0);
  s.w.fill(0.0);
  s.p.fill(0.0);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j <= g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (j < g.ny) {
          s.u(i, j, k) = stored.u.sample(g.x_face(i), g.yc(j), g.z_centre(k));
          s.w(i, j, k) = stored.w.sample(g.x_centre(i), g.yc(j), g.z_face(k));
        }
        s.v(i, j, k) = stored.v.sample(g.x_centre(i), g.y_face[j], g.z_centre(k));
      }
  flow.project();
  // The projection's pressure and drive shift belong to no step. A held flow
  // rate starts from the developed flow's drive; a held pressure gradient is the
  // case's own (1: u_tau = 1), not that of the run the state came from, which
  // may have held a flow rate at another Re_tau.
  s.p.fill(0.0);
  s.time = f.read_scalar("time");
  s.step = 0;
  s.dpdx_drive = flow.params().driving == Driving::FlowRate ? f.read_scalar("dpdx_drive") : 1.0;
  flow.apply_boundary_conditions();
}

} // namespace salto
