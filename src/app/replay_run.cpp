// Grains in a stored LES: the snapshots an earlier run wrote (run.snapshot_interval)
// are replayed linearly in time between consecutive ones, looping over the
// stored period when the particle run is longer (the thesis's method). No LES
// is built: two snapshots are in memory at a time, or all when they fit.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/group_outputs.hpp"
#include "app/output_folder.hpp"
#include "app/retry_advice.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_support.hpp"
#include "core/checkpoint_clock.hpp"
#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/json_writer.hpp"
#include "core/machine_memory.hpp"
#include "core/mpi_comm.hpp"
#include "core/progress.hpp"
#include "core/run_clock.hpp"
#include "core/stop_request.hpp"
#include "coupling/grains_in_flow.hpp"
#include "coupling/openfoam_channel.hpp"
#include "coupling/snapshot_file.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {

// The stored flow a replay reads: an OpenFOAM case folder or the snapshots.h5
// of an earlier salto LES. All snapshots are kept in memory when they fit in a
// quarter of what the machine has available (cheap replays of short stored
// periods); otherwise two at a time are read in turn.
class StoredFlow {
public:
  StoredFlow(const PreparedRun& run, const ChannelGrid& grid, const FlowParams& fp, MPI_Comm comm)
      : file_(run.settings.replay_file), grid_(grid), fp_(fp), comm_(comm), state_(grid),
        earlier_(grid), later_(grid) {
    if (is_openfoam_case(file_))
      foam_.emplace(file_, grid, run.scene.real("flow.replay.openfoam_u_tau"),
                    run.scene.real("flow.replay.openfoam_h"));
    times_ = foam_ ? foam_->times() : snapshot_times(file_, grid, comm, fp_.roughness.height);
    cached_ = FlowSnapshot::bytes(grid) * static_cast<double>(times_.size()) <
              0.25 * available_memory_bytes();
  }

  [[nodiscard]] const std::vector<double>& times() const { return times_; }
  [[nodiscard]] double period() const { return times_.back() - times_.front(); }
  [[nodiscard]] bool cached() const { return cached_; }
  [[nodiscard]] const std::string& file() const { return file_; }

  // Reads what the replay starts from (every snapshot when cached); returns the first.
  const FlowSnapshot* start() {
    if (!cached_) {
      load(0, later_);
      return &later_;
    }
    for (std::size_t n = 0; n < times_.size(); ++n) {
      cache_.emplace_back(grid_);
      load(n, cache_.back());
    }
    return &cache_[0];
  }
  // Back to the first snapshot when the stored period has been gone through.
  void rewind() {
    if (!cached_) load(0, later_);
  }
  // Ready for levels(next) without the intervals before it (a continued run).
  void seek(std::size_t next) {
    if (!cached_ && next >= 1 && next < times_.size()) load(next - 1, later_);
  }
  // The two levels around the stored interval that ends at snapshot `next` (>= 1),
  // reached in order.
  std::pair<const FlowSnapshot*, const FlowSnapshot*> levels(std::size_t next) {
    if (cached_) return {&cache_[next - 1], &cache_[next]};
    std::swap(earlier_, later_);
    load(next, later_);
    return {&earlier_, &later_};
  }

private:
  void load(std::size_t n, FlowSnapshot& into) {
    if (foam_)
      foam_->read(n, fp_.bottom, fp_.top, comm_, state_);
    else
      read_snapshot(file_, static_cast<int>(n), grid_, fp_.bottom, fp_.top, comm_, state_);
    into.capture(state_, comm_);
  }

  std::string file_;
  const ChannelGrid& grid_;
  const FlowParams& fp_;
  MPI_Comm comm_;
  std::optional<OpenFoamChannel> foam_;
  std::vector<double> times_;
  bool cached_ = false;
  FlowState state_; // what a snapshot is read into
  std::vector<FlowSnapshot> cache_;
  FlowSnapshot earlier_, later_;
};

// A replay loops over the stored period (h/u_tau), so one shorter than a
// group's step (d/u* -> h/u_tau) would never advance.
void check_period(const std::vector<GrainGroup>& groups, const StoredFlow& stored) {
  for (const auto& g : groups) {
    const double step_h = g.setup().dt * g.d_over_h();
    if (stored.period() < step_h)
      throw InputError("flow.replay.file: '" + stored.file() + "' spans " +
                       short_number(stored.period()) + " h/u_tau, less than one grain step (" +
                       short_number(step_h) + " h/u_tau" +
                       (g.name().empty() ? "" : " in group '" + g.name() + "'") +
                       "); store a longer period (run.snapshot_interval, run.end_time)");
  }
}

void print_replay_header(const PreparedRun& run, const std::vector<GrainGroup>& groups,
                         const StoredFlow& stored) {
  const GrainGroup& g = groups.front();
  std::fprintf(stderr,
               "salto: case '%s': %lld grains%s in %zu stored snapshots (%.3f h/u_tau, "
               "looped%s), d/h = %.4f, dt = %g d/u*\n",
               run.scene.name().c_str(), run.grain_count(),
               groups.size() > 1 ? (" in " + std::to_string(groups.size()) + " groups").c_str()
                                 : "",
               stored.times().size(), stored.period(), stored.cached() ? ", in memory" : "",
               g.d_over_h(), g.setup().dt);
}

// Where a replay stands between stored intervals: the loops over the period
// so far, the next interval (ending at snapshot `next`), the groups still running
// and the particle-step cap of each (run.steps more than it had at the start).
struct ReplayPlace {
  long long cycle = 0;
  std::size_t next = 1;
  std::vector<char> active;
  std::vector<long long> step_cap;
  // What a checkpoint keeps: a group stopped by the step cap alone runs on
  // when continued.
  [[nodiscard]] std::vector<double> record(const std::vector<GrainGroup>& groups) const {
    std::vector<double> r = {static_cast<double>(cycle), static_cast<double>(next)};
    for (const auto& g : groups)
      r.push_back(RunClock::fits_before(g.system()->time(), g.setup().dt, g.setup().end_time));
    return r;
  }
};

// The replay's checkpoint: its record and place, and every group's grains.
void write_replay_checkpoint(const PreparedRun& run, std::vector<GrainGroup>& groups,
                             const ReplayPlace& place) {
  write_hdf5_atomically((run.output / "checkpoint.h5").string(), Comm().get(), [&](H5File& f) {
    RunRecord record;
    record.loop = place.record(groups);
    write_run_record(f, run, record);
    for (std::size_t i = 0; i < groups.size(); ++i)
      groups[i].write_state(f, "grains/" + std::to_string(i));
  });
}

// Every group through the stored intervals in turn, looping over the period,
// until each reaches its end time; returns the signal that stopped it early, or 0.
int replay_groups(const PreparedRun& run, const RunOptions& options,
                  std::vector<GrainGroup>& groups, StoredFlow& stored, FlowLevels& levels,
                  ReplayPlace& place) {
  const Comm world;
  const std::vector<double>& times = stored.times();
  double end_time = 0.0; // the longest group's, d/u*
  for (const auto& g : groups)
    end_time = std::max(end_time, g.setup().end_time);
  ProgressReporter progress(world.is_root() && !options.quiet, run.settings.progress_interval_s, 0,
                            end_time);
  CheckpointClock checkpoints(run.settings.checkpoint_wall_s);
  long long intervals = 0; // of this run
  stored.seek(place.next);
  while (std::find(place.active.begin(), place.active.end(), 1) != place.active.end()) {
    if (place.next == times.size()) { // loop: continue in time from the first snapshot
      place.next = 1;
      ++place.cycle;
      for (auto& g : groups)
        g.sampler().set_time_origin(times.front() -
                                    static_cast<double>(place.cycle) * stored.period());
      stored.rewind();
    }
    const auto [a, b] = stored.levels(place.next);
    levels.set(*a, *b, world.get());
    for (std::size_t i = 0; i < groups.size(); ++i) {
      if (!place.active[i]) continue;
      place.active[i] =
          groups[i].advance_to(times[place.next], groups[i].setup().end_time, place.step_cap[i]);
    }
    ++place.next;
    ++intervals;
    const ParticleSystem& lead = *groups.front().system();
    progress.update(lead.steps(), lead.time(), groups.front().setup().dt, 0.0);
    const CheckpointClock::Between now = checkpoints.poll(world);
    if (now.stop != 0) return now.stop;
    if (now.checkpoint || RunClock::due(intervals, run.settings.checkpoint_interval)) {
      write_replay_checkpoint(run, groups, place);
      checkpoints.written();
    }
  }
  return 0;
}

// The scene's own grains write the run's summary.json; named groups write
// theirs and are listed in the run's.
void finish_replay(const PreparedRun& run, const RunOptions& options,
                   std::vector<GrainGroup>& groups, double wall_s, int stopped) {
  const FinishedGroups done = finish_groups(run, groups, wall_s, stopped);
  if (!Comm().is_root()) return;
  for (const auto& [name, folder, r] : done.results) {
    if (name.empty()) {
      write_particle_summary(run, options, r, wall_s, 0.0, stopped); // d_over_h is in r
    } else if (!options.quiet) {
      std::fprintf(stderr, "  group %s:\n  ", name.c_str());
      print_particle_result(r, folder);
    }
  }
  if (done.summary_groups.empty()) return;
  toml::table timing;
  timing["wall_s"] = wall_s;
  timing["mpi_ranks"] = Comm().size();
  toml::table root;
  root["case"] = run.scene.resolved();
  root["groups"] = done.summary_groups;
  root["timing"] = timing;
  root["status"] = stopped ? std::string("stopped by ") + signal_name(stopped) : "ok";
  write_summary_json(run.output, toml::value(root));
}

} // namespace

int run_replay_case(const PreparedRun& run, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const Comm world;
  const ChannelGrid grid(grid_spec_from_case(run.scene), world.rank(), world.size());
  const FlowParams fp = flow_params_from_case(run.scene);
  StoredFlow stored(run, grid, fp, world.get());
  std::vector<GrainGroup> groups =
      make_grain_groups(group_specs(run), grid, fp.re_tau, world.get());
  check_period(groups, stored);
  const SampleNeeds needs = combined_needs(groups);
  FlowLevels levels(grid, needs, any_single_precision(groups));
  levels.hold(*stored.start(), world.get());
  const std::string& restart = run.settings.restart;
  ReplayPlace place;
  if (restart.empty()) {
    for (auto& g : groups)
      g.release(&levels, stored.times().front(), fp.roughness.height);
    for (const auto& g : groups)
      place.active.push_back(
          RunClock(g.setup().end_time, run.settings.steps).fits(0.0, g.setup().dt, 0) ? 1 : 0);
  } else {
    const RunRecord record = read_run_record(restart, run); // refuses another computation
    if (record.loop.size() != 2 + groups.size() || record.loop[1] < 1 ||
        record.loop[1] > static_cast<double>(stored.times().size()))
      throw InputError(restart + ": its replay record does not fit this replay (a corrupt file)");
    place.cycle = static_cast<long long>(record.loop[0]);
    place.next = static_cast<std::size_t>(record.loop[1]);
    for (std::size_t i = 0; i < groups.size(); ++i)
      place.active.push_back(record.loop[2 + i] != 0.0 ? 1 : 0);
  }
  point_group_outputs(run, groups);
  if (!restart.empty()) {
    H5File file(restart, H5File::Mode::Read, world.get());
    for (std::size_t i = 0; i < groups.size(); ++i)
      groups[i].read_state(file, "grains/" + std::to_string(i), &levels, fp.roughness.height);
  }
  // Every input is read and checked: the first write.
  std::vector<fs::path> keep = kept_by_continued_run(run);
  keep.emplace_back(run.settings.replay_file); // the stored LES may sit in the folder
  const OutputFolder folder(run.output, keep, options.command_line());
  open_group_outputs(run, groups);
  for (const auto& g : groups)
    place.step_cap.push_back(g.system()->steps() +
                             std::min(run.settings.steps, (1LL << 62) - g.system()->steps()));
  if (world.is_root() && !options.quiet) print_replay_header(run, groups, stored);
  int stopped = 0;
  try {
    stopped = replay_groups(run, options, groups, stored, levels, place);
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + "; " + retry_advice(run, options, e.step_key, ""),
                         e.step_key);
  }
  write_replay_checkpoint(run, groups, place);
  finish_replay(run, options, groups, seconds_since(t_start), stopped);
  return stopped ? stopped_exit_code(stopped) : 0;
}

} // namespace salto
