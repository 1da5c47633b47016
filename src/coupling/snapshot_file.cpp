#include "coupling/snapshot_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace salto {

namespace {
std::string group(int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "s%06d", n);
  return buf;
}
} // namespace

void check_snapshots_to_continue(const std::string& path, long long keep, MPI_Comm comm) {
  if (!std::filesystem::exists(path))
    throw InputError(path + ": a continued run appends to the " + std::to_string(keep) +
                     " snapshots it held at the checkpoint, and it is missing: continue in the "
                     "run's own output folder");
  std::size_t have = 0;
  try {
    H5File f(path, H5File::Mode::Read, comm);
    have = f.read_array("times").size();
  } catch (const InputError& e) {
    // A write into it that failed (a full disk) leaves it unreadable: it is
    // appended in place, not written beside and renamed as a checkpoint is.
    throw InputError(std::string(e.what()) +
                     ": the snapshots a continued run appends to cannot be read; continue "
                     "without them with --set run.snapshot_interval=0, or start a new run from "
                     "the checkpoint's flow (flow.init.type = \"state\")");
  }
  if (static_cast<long long>(have) < keep)
    throw InputError(path + ": holds " + std::to_string(have) + " snapshots, fewer than the " +
                     std::to_string(keep) + " of the checkpoint the run continues from");
}

SnapshotWriter::SnapshotWriter(std::string path, const ChannelGrid& g, MPI_Comm comm,
                               double roughness_height)
    : path_(std::move(path)), g_(g), comm_(comm) {
  H5File f(path_, H5File::Mode::Create, comm_);
  f.write_array("grid_y_face", g.y_face);
  f.write_scalar("roughness_height", roughness_height);
  f.write_array("grid_dims", {double(g.nx), double(g.ny), double(g.nz), g.lx, g.lz});
}

SnapshotWriter::SnapshotWriter(std::string path, const ChannelGrid& g, MPI_Comm comm,
                               long long keep)
    : path_(std::move(path)), g_(g), comm_(comm) {
  check_snapshots_to_continue(path_, keep, comm_);
  H5File f(path_, H5File::Mode::Append, comm_);
  times_ = f.read_array("times");
  for (auto n = static_cast<int>(times_.size()) - 1; n >= keep; --n)
    H5Ldelete(f.id(), group(n).c_str(), H5P_DEFAULT);
  times_.resize(static_cast<std::size_t>(keep));
  H5Ldelete(f.id(), "times", H5P_DEFAULT);
  f.write_array("times", times_);
}

void SnapshotWriter::write(const FlowState& s) {
  const int n = count();
  {
    H5File f(path_, H5File::Mode::Append, comm_);
    const std::string grp = group(n);
    f.write_field(grp + "/u", s.u, g_.ny, g_);
    f.write_field(grp + "/v", s.v, g_.ny + 1, g_);
    f.write_field(grp + "/w", s.w, g_.ny, g_);
    f.write_scalar(grp + "/time", s.time);
    times_.push_back(s.time);
    if (f.has("times")) H5Ldelete(f.id(), "times", H5P_DEFAULT);
    f.write_array("times", times_);
  }
}

std::vector<double> snapshot_times(const std::string& path, const ChannelGrid& g, MPI_Comm comm,
                                   double roughness_height) {
  if (!std::filesystem::exists(path))
    throw InputError("flow.replay.file: '" + path + "' not found");
  H5File f(path, H5File::Mode::Read, comm);
  const auto dims = f.read_array("grid_dims");
  const auto y = f.read_array("grid_y_face");
  bool same = dims.size() == 5 && dims[0] == g.nx && dims[1] == g.ny && dims[2] == g.nz &&
              std::abs(dims[3] - g.lx) < 1e-12 && std::abs(dims[4] - g.lz) < 1e-12 &&
              y.size() == g.y_face.size();
  for (std::size_t j = 0; same && j < y.size(); ++j)
    same = std::abs(y[j] - g.y_face[j]) < 1e-12;
  if (!same)
    throw InputError("flow.replay.file: '" + path +
                     "' was written on another grid than the case's flow.grid keys");
  if (f.has("roughness_height")) { // the first snapshot files lack it
    const double stored = f.read_scalar("roughness_height");
    if (!(std::abs(stored - roughness_height) <= 1e-12))
      throw InputError("flow.replay.file: '" + path +
                       "' was written by an LES with "
                       "flow.roughness.height = " +
                       short_number(stored) + ", the case has " + short_number(roughness_height) +
                       ": the grains' bed is the LES's, set the same height");
  }
  const auto t = f.read_array("times");
  if (t.size() < 2)
    throw InputError("flow.replay.file: '" + path + "' holds fewer than 2 snapshots");
  for (std::size_t n = 0; n < t.size(); ++n) { // read_array refused non-finite times
    if (n > 0 && !(t[n] > t[n - 1]))
      throw InputError("flow.replay.file: '" + path + "': snapshot times must increase; " +
                       "snapshot " + std::to_string(n) + " is at t = " + short_number(t[n]) +
                       " after t = " + short_number(t[n - 1]));
  }
  return t;
}

void read_snapshot(const std::string& path, int n, const ChannelGrid& g, WallCondition bottom,
                   WallCondition top, MPI_Comm comm, FlowState& s) {
  H5File f(path, H5File::Mode::Read, comm);
  const std::string grp = group(n);
  f.read_field(grp + "/u", s.u, g.ny, g);
  f.read_field(grp + "/v", s.v, g.ny + 1, g);
  f.read_field(grp + "/w", s.w, g.ny, g);
  s.time = f.read_scalar(grp + "/time"); // read_field and read_scalar refuse non-finite values
  apply_boundary_conditions(s, bottom, top, comm);
}

} // namespace salto
