#include "flow/flow_output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

void write_checkpoint(const std::string& path, const ChannelFlow& flow, FlowStatistics& stats,
                      const std::function<void(H5File&)>& more) {
  const ChannelGrid& g = flow.grid();
  const FlowState& s = flow.state();
  // A checkpoint is a state to continue from: one that is not finite is not
  // written (and the one on disk stays the newest good one).
  long long bad = 0;
  for (const Field3* f : {&s.u, &s.v, &s.w, &s.p})
    bad += count_nonfinite(f->data(), f->size());
  bad = Comm(flow.comm()).sum(bad);
  if (bad > 0 || !std::isfinite(s.time) || !std::isfinite(s.dpdx_drive))
    throw NumericalError("the flow state at step " + std::to_string(s.step) + " holds " +
                         std::to_string(bad) + " non-finite value(s): no checkpoint written");
  write_hdf5_atomically(path, flow.comm(), [&](H5File& f) {
    f.write_field("u", s.u, g.ny, g);
    f.write_field("v", s.v, g.ny + 1, g);
    f.write_field("w", s.w, g.ny, g);
    f.write_field("p", s.p, g.ny, g);
    f.write_scalar("time", s.time);
    f.write_scalar("step", static_cast<double>(s.step));
    f.write_scalar("dpdx_drive", s.dpdx_drive);
    f.write_array("grid_y_face", g.y_face);
    f.write_array("grid_dims", {double(g.nx), double(g.ny), double(g.nz), g.lx, g.lz});
    f.write_array("stats_sums", stats.raw());
    f.write_array("stats_meta",
                  {static_cast<double>(stats.raw_samples()), stats.raw_time_window(),
                   stats.raw_last_time(), stats.raw_tau_sum(), stats.raw_layer_sum()});
    f.write_array("step_memory", flow.step_memory());
    if (more) more(f);
  });
}

void read_checkpoint(const std::string& path, ChannelFlow& flow, FlowStatistics& stats) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": checkpoint not found");
  const ChannelGrid& g = flow.grid();
  FlowState& s = flow.state();
  H5File f(path, H5File::Mode::Read, flow.comm());
  if (f.has("grid_dims")) { // the first checkpoints lack it
    const auto dims = f.read_array("grid_dims");
    const double have[5] = {double(g.nx), double(g.ny), double(g.nz), g.lx, g.lz};
    const char* keys[5] = {"nx", "ny", "nz", "lx", "lz"};
    for (int n = 0; n < 5 && dims.size() == 5; ++n)
      if (std::abs(dims[n] - have[n]) > 1e-12 * std::max(1.0, std::abs(have[n])))
        throw InputError(path + ": checkpoint has flow.grid." + keys[n] + " = " +
                         short_number(dims[n]) + ", the case has " + short_number(have[n]) +
                         "; a restart continues on the same grid and box");
  }
  const auto y_face = f.read_array("grid_y_face");
  if (y_face.size() != g.y_face.size())
    throw InputError(path + ": checkpoint has ny = " + std::to_string(y_face.size() - 1) +
                     ", the case has ny = " + std::to_string(g.ny));
  for (std::size_t j = 0; j < y_face.size(); ++j)
    if (std::abs(y_face[j] - g.y_face[j]) > 1e-12)
      throw InputError(path + ": checkpoint y grid differs from the case's (stretching)");
  f.read_field("u", s.u, g.ny, g);
  f.read_field("v", s.v, g.ny + 1, g);
  f.read_field("w", s.w, g.ny, g);
  f.read_field("p", s.p, g.ny, g);
  s.time = f.read_scalar("time");
  s.step = static_cast<long long>(f.read_scalar("step"));
  s.dpdx_drive = f.read_scalar("dpdx_drive");
  const auto sums = f.read_array("stats_sums");
  const auto meta = f.read_array("stats_meta");
  if (sums.size() == stats.raw().size() && (meta.size() == 4 || meta.size() == 5)) {
    stats.raw() = sums;
    stats.raw_samples() = static_cast<long long>(meta[0]);
    stats.raw_time_window() = meta[1];
    stats.raw_last_time() = meta[2];
    stats.raw_tau_sum() = meta[3];
    stats.raw_layer_sum() = meta.size() > 4 ? meta[4] : 0.0; // older checkpoints: smooth walls
  }
  if (f.has("step_memory")) flow.restore_step_memory(f.read_array("step_memory"));
  flow.apply_boundary_conditions();
}

void write_fields(const std::string& h5_path, const std::string& xdmf_path,
                  const ChannelFlow& flow) {
  const ChannelGrid& g = flow.grid();
  const FlowState& s = flow.state();
  Field3 uc(g.nx, g.ny, g.nz_local), vc(g.nx, g.ny, g.nz_local), wc(g.nx, g.ny, g.nz_local);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        uc(i, j, k) = 0.5 * (s.u(i, j, k) + s.u(i + 1, j, k));
        vc(i, j, k) = 0.5 * (s.v(i, j, k) + s.v(i, j + 1, k));
        wc(i, j, k) = 0.5 * (s.w(i, j, k) + s.w(i, j, k + 1));
      }
  {
    H5File f(h5_path, H5File::Mode::Create, flow.comm());
    f.write_field("u", uc, g.ny, g);
    f.write_field("v", vc, g.ny, g);
    f.write_field("w", wc, g.ny, g);
    f.write_field("p", s.p, g.ny, g);
    if (flow.nu_t()) f.write_field("nu_t", *flow.nu_t(), g.ny, g);
    std::vector<double> x(g.nx), y(g.ny), z(g.nz);
    for (int i = 0; i < g.nx; ++i)
      x[i] = g.x_centre(i);
    for (int j = 0; j < g.ny; ++j)
      y[j] = g.yc(j);
    for (int k = 0; k < g.nz; ++k)
      z[k] = (k + 0.5) * g.dz;
    f.write_array("x", x);
    f.write_array("y", y);
    f.write_array("z", z);
  }
  int rank = 0;
  MPI_Comm_rank(flow.comm(), &rank);
  if (rank != 0) return;
  const std::string h5_name = std::filesystem::path(h5_path).filename().string();
  std::ofstream x(xdmf_path);
  const std::string dims =
      std::to_string(g.nz) + " " + std::to_string(g.ny) + " " + std::to_string(g.nx);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"channel\" GridType=\"Uniform\">\n"
    << "   <Time Value=\"" << s.time << "\"/>\n"
    << "   <Topology TopologyType=\"3DRectMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "   <Geometry GeometryType=\"VXVYVZ\">\n";
  for (const auto& [axis, n] : {std::pair{"x", g.nx}, std::pair{"y", g.ny}, std::pair{"z", g.nz}})
    x << "    <DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">" << h5_name << ":/" << axis << "</DataItem>\n";
  x << "   </Geometry>\n";
  std::vector<std::string> names = {"u", "v", "w", "p"};
  if (flow.nu_t()) names.emplace_back("nu_t");
  for (const auto& name : names)
    x << "   <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "    <DataItem Dimensions=\"" << dims << "\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">" << h5_name << ":/" << name << "</DataItem>\n   </Attribute>\n";
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
}

} // namespace salto
