#include "app/run_support.hpp"

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "flow/channel_flow.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

PreparedRun prepare(const RunOptions& options) {
  PreparedRun r{CaseFile::load(options.case_path, options.overrides), {}};
  r.output = options.output_dir.empty() ? fs::path("output") / r.scene.name()
                                        : fs::path(options.output_dir);
  const std::string mode = r.scene.text("flow.mode");
  if (mode == "replay" && r.scene.text("flow.replay.file").empty())
    throw InputError(r.scene.origin() + ": key 'flow.replay.file' must name the snapshots.h5 "
                                        "of an earlier run for flow.mode = \"replay\"");
  if ((mode == "replay" || mode == "les") && r.scene.integer("particles.count") > 0) {
    (void)particle_setup_from_case(r.scene);
    if (r.scene.integer("flow.grid.nz") < 2 * Comm().size())
      throw InputError(r.scene.origin() + ": key 'flow.grid.nz' must give every rank at least 2 "
                                          "z-planes when grains are in the flow");
  }
  if (mode == "les" || mode == "replay") {
    const GridSpec spec = grid_spec_from_case(r.scene);
    const Comm world;
    ChannelGrid grid(spec, world.rank(), world.size()); // checks nz against the rank count
    if (spec.nx % 2 != 0)
      throw InputError(r.scene.origin() + ": key 'flow.grid.nx' must be even for the real FFT");
  } else {
    (void)particle_setup_from_case(r.scene); // throws on inconsistent particle keys
  }
  (void)r.scene.sweep_entries(); // a malformed [sweep] table is an input error too
  const std::string restart = r.scene.text("run.restart");
  if (!restart.empty() && !fs::exists(restart))
    throw InputError(r.scene.origin() + ": key 'run.restart': file '" + restart + "' not found");
  if (fs::exists(r.output) && !fs::is_directory(r.output))
    throw InputError("output path '" + r.output.string() + "' exists and is not a folder");
  return r;
}

} // namespace salto
