#include "app/run_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/scene_checks.hpp"
#include "core/errors.hpp"
#include "core/machine_memory.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/flow_levels.hpp"
#include "flow/channel_flow.hpp"
#include "flow/poisson_petsc.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

RunSettings run_settings_from_case(const CaseFile& scene) {
  RunSettings r;
  r.flow_mode = flow_mode_from_text(scene.text("flow.mode"));
  r.steps = scene.integer("run.steps");
  r.end_time = scene.real("run.end_time");
  r.progress_interval_s = scene.real("run.progress_interval_s");
  r.checkpoint_interval = scene.integer("run.checkpoint_interval");
  r.checkpoint_wall_s = 60.0 * scene.real("run.checkpoint_wall_interval");
  r.history_interval = scene.integer("run.history_interval");
  r.snapshot_interval = scene.integer("run.snapshot_interval");
  r.restart = scene.text("run.restart");
  r.write_fields = scene.boolean("run.write_fields");
  r.init.seed = static_cast<std::uint64_t>(scene.integer("run.seed"));
  r.stats_start = scene.real("flow.stats.start_time");
  r.stats_interval = scene.integer("flow.stats.interval");
  r.init.type = scene.text("flow.init.type");
  r.init.amplitude = scene.real("flow.init.amplitude");
  r.init_file = scene.text("flow.init.file");
  r.replay_file = scene.text("flow.replay.file");
  return r;
}

FlowMode flow_mode_from_text(const std::string& text) {
  if (text == "les") return FlowMode::Les;
  if (text == "replay") return FlowMode::Replay;
  if (text == "loglaw") return FlowMode::LogLaw;
  if (text == "quiescent") return FlowMode::Quiescent;
  throw InputError("key 'flow.mode': unknown flow '" + text + "'"); // the schema refuses it first
}

const char* flow_mode_name(FlowMode mode) {
  switch (mode) {
  case FlowMode::Les:
    return "les";
  case FlowMode::Replay:
    return "replay";
  case FlowMode::LogLaw:
    return "loglaw";
  case FlowMode::Quiescent:
    return "quiescent";
  }
  return "?";
}

namespace {

// Measured footprints (2-core AMD EPYC VM): about 180 B per LES cell,
// 2.7 kB per grain (its Basset history), 50 MB per process (MPI, PETSc, HDF5).
constexpr double kBytesPerLesCell = 200.0, kBytesPerGrain = 3000.0, kBytesPerProcess = 50e6;

// A group's collision cell table (cells of at least 1 d, 64 rows of them:
// particles/cell_list.cpp) and its dispersion recorder (the origins alive at
// once, 24 B a grain each, and 5 sums per lag), on the root.
double grain_search_and_record_bytes(const GroupRun& g) {
  constexpr double kCellBytesPerBedArea = 64.0 * 4.0; // B per d^2 of bed
  const ParticleRunSetup& s = g.particles;
  const auto [lx, lz] = seeded_footprint(g.scene, s.params);
  const double cells = s.collisions ? kCellBytesPerBedArea * lx * lz : 0.0;
  const double max_lag = static_cast<double>(g.scene.integer("particles.stats.max_lag"));
  const double origins =
      std::ceil(max_lag / static_cast<double>(g.scene.integer("particles.stats.origin_every")));
  return cells + 24.0 * static_cast<double>(s.count) * origins + 40.0 * max_lag;
}

// One rank's memory before anything is allocated, by what its flow mode holds:
// the LES's fields, a replay's two snapshots and the state they are read into
// (counted as a third snapshot), or grains alone.
double estimated_bytes_per_rank(const PreparedRun& r) {
  const Comm world;
  double bytes =
      kBytesPerGrain * static_cast<double>(r.grain_count()) / world.size() + kBytesPerProcess;
  for (const auto& g : r.groups)
    bytes += grain_search_and_record_bytes(g) / world.size();
  if (r.settings.flow_mode == FlowMode::Les)
    bytes += kBytesPerLesCell * grid_spec_from_case(r.scene).cells() / world.size();
  if (r.settings.flow_mode == FlowMode::Replay) {
    const ChannelGrid grid(grid_spec_from_case(r.scene), world.rank(), world.size());
    bytes += 3.0 * FlowSnapshot::bytes(grid) + FlowLevels::bytes(grid);
  }
  return bytes;
}

// Refused when the ranks on this machine would need more than it has available.
void check_memory(const PreparedRun& r) {
  const Comm world;
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(world.get(), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int ranks_here = 1;
  MPI_Comm_size(node, &ranks_here);
  MPI_Comm_free(&node);
  const double cells =
      in_channel(r.settings.flow_mode) ? grid_spec_from_case(r.scene).cells() : 0.0;
  const double needed = estimated_bytes_per_rank(r) * ranks_here;
  const double available = available_memory_bytes();
  if (available > 0.0 && needed > available)
    throw InputError(r.scene.origin() + ": the scene needs about " +
                     short_number(needed / 1073741824.0) + " GiB on this machine (" +
                     short_number(cells) + " cells, " + std::to_string(r.grain_count()) +
                     " grains, " + std::to_string(ranks_here) + " rank(s) here); " +
                     short_number(available / 1073741824.0) +
                     " GiB are available: fewer cells (flow.grid.*) or grains (particles.count), "
                     "or more machines");
}

// The grains the run carries: the scene's groups, else its own grains.
void collect_groups(PreparedRun& r) {
  if (r.scene.has_groups()) {
    if (!in_channel(r.settings.flow_mode))
      throw InputError(r.scene.origin() +
                       ": [[particles.group]] needs a flow the groups share "
                       "(flow.mode = \"les\" or \"replay\"); over the " +
                       flow_mode_name(r.settings.flow_mode) +
                       " flow, run each group as its own scene (salto sweep)");
    for (auto& g : r.scene.groups()) {
      r.groups.push_back({g.name, g.scene, particle_setup_from_case(g.scene)});
      if (r.groups.back().particles.count == 0)
        throw InputError(g.scene.origin() + ": key 'particles.count' is 0: a group needs grains");
    }
  } else if (r.particles.count > 0) {
    r.groups.push_back({"", r.scene, r.particles});
  }
}

// Each group's particle keys, and how densely it seeds its bed: the channel's
// floor in d, or particles.lx x lz.
void check_groups(const PreparedRun& r) {
  const bool channel = in_channel(r.settings.flow_mode);
  if (!channel) check_particle_setup(r.particles, r.scene.origin());
  for (const auto& g : r.groups) {
    const ParticleRunSetup& particles = g.particles;
    const std::string& origin = g.scene.origin();
    check_particle_setup(particles, origin);
    const auto [lx, lz] = seeded_footprint(g.scene, particles.params);
    const double fraction = check_seeding_density(particles, lx, lz, origin);
    if (particles.collisions && fraction > kDiluteLimit && Comm().is_root())
      std::fprintf(stderr,
                   "salto: warning: %s: the grains fill %s %% of their seeding layer by volume, "
                   "past the dilute range (%s %%) the binary collision model stands for; "
                   "results there are the model's, not a dense granular flow's\n",
                   origin.c_str(), short_number(100.0 * fraction).c_str(),
                   short_number(100.0 * kDiluteLimit).c_str());
  }
}

// The channel's grid against the rank count and the FFT.
void check_channel(const PreparedRun& r) {
  const FlowMode mode = r.settings.flow_mode;
  if (mode == FlowMode::Replay && r.settings.replay_file.empty())
    throw InputError(r.scene.origin() + ": key 'flow.replay.file' must name the snapshots.h5 "
                                        "of an earlier run for flow.mode = \"replay\"");
  if (!in_channel(mode)) return;
  const GridSpec spec = grid_spec_from_case(r.scene);
  const Comm world;
  if (!r.groups.empty() && spec.nz < 2 * world.size())
    throw InputError(r.scene.origin() + ": key 'flow.grid.nz' must give every rank at least 2 "
                                        "z-planes when grains are in the flow");
  ChannelGrid grid(spec, world.rank(), world.size()); // checks nz against the rank count
  if (spec.nx % 2 != 0)
    throw InputError(r.scene.origin() + ": key 'flow.grid.nx' must be even for the real FFT");
}

// The files the flow starts from: a checkpoint to continue, or a state to interpolate.
void check_start_files(const PreparedRun& r) {
  const std::string& restart = r.settings.restart;
  if (!restart.empty() && !fs::exists(restart))
    throw InputError(r.scene.where("run.restart") + ": key 'run.restart': file '" + restart +
                     "' not found");
  if (!restart.empty() && !fs::is_regular_file(restart))
    throw InputError(r.scene.where("run.restart") + ": key 'run.restart': '" + restart +
                     "' is not a checkpoint file (a folder or a device)");
  if (r.settings.init.type != "state" || r.settings.flow_mode != FlowMode::Les) return;
  const std::string& file = r.settings.init_file;
  if (!restart.empty())
    throw InputError(r.scene.where("flow.init.type") +
                     ": key 'flow.init.type': \"state\" and run.restart both start the flow "
                     "from a file: give one (run.restart continues on the same grid)");
  if (file.empty())
    throw InputError(r.scene.where("flow.init.type") +
                     ": key 'flow.init.file': flow.init.type = \"state\" needs the checkpoint "
                     "to interpolate");
  if (!fs::is_regular_file(file))
    throw InputError(r.scene.where("flow.init.file") + ": key 'flow.init.file': file '" + file +
                     "' not found (or not a file)");
}

} // namespace

PreparedRun prepare(const RunOptions& options) {
  return prepare_scene(CaseFile::load(options.case_path, options.overrides), options);
}

PreparedRun prepare_scene(const CaseFile& scene, const RunOptions& options) {
  PreparedRun r{scene, {}, {}, {}, {}};
  r.settings = run_settings_from_case(r.scene);
  r.output = options.output_dir.empty() ? fs::path("output") / r.scene.name()
                                        : fs::path(options.output_dir);
  r.particles = particle_setup_from_case(r.scene);
  collect_groups(r);
  check_groups(r);
  check_scene_physics(r);
  check_channel(r);
  (void)r.scene.sweep_entries(); // a malformed [sweep] table is an input error too
  check_start_files(r);
  if (!command_line_petsc_options().empty() &&
      (r.settings.flow_mode != FlowMode::Les || r.scene.text("flow.pressure.solver") != "petsc"))
    throw InputError("PETSc options on the command line ('" + command_line_petsc_options() +
                     "') act only on flow.pressure.solver = \"petsc\" in an LES; this scene "
                     "does not use PETSc");
  check_memory(r);
  if (fs::exists(r.output) && !fs::is_directory(r.output))
    throw InputError("output path '" + r.output.string() + "' exists and is not a folder");
  return r;
}

} // namespace salto
