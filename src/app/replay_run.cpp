// Grains in a stored LES: the snapshots an earlier run wrote (run.snapshot_interval)
// are replayed linearly in time between consecutive ones, looping over the
// stored period when the particle run is longer (the thesis's method). Only two
// snapshots are in memory at a time; no LES is built.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/run_support.hpp"
#include "core/errors.hpp"
#include "core/json_writer.hpp"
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

int run_replay_case(const PreparedRun& run, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const CaseFile& scene = run.scene;
  const RunSettings& rs = run.settings;
  const Comm world;
  const ChannelGrid grid(grid_spec_from_case(scene), world.rank(), world.size());
  const FlowParams fp = flow_params_from_case(scene);
  const std::string& file = rs.replay_file;
  // An OpenFOAM case folder, or the snapshots.h5 of an earlier salto LES.
  std::optional<OpenFoamChannel> foam;
  if (is_openfoam_case(file))
    foam.emplace(file, grid, scene.real("flow.replay.openfoam_u_tau"),
                 scene.real("flow.replay.openfoam_h"));
  const std::vector<double> times =
      foam ? foam->times() : snapshot_times(file, grid, world.get(), fp.roughness.height);
  std::vector<GrainGroupSpec> specs;
  for (const auto& g : run.groups)
    specs.push_back(grain_group_from_case(g.name, g.scene));
  std::vector<GrainGroup> groups = make_grain_groups(specs, grid, fp.re_tau, world.get());
  const SampleNeeds needs = combined_needs(groups);
  // Stored period (h/u_tau) against one grain step (d/u* -> h/u_tau): a replay
  // loops over the period, so one shorter than a step would never advance.
  const double period = times.back() - times.front();
  for (const auto& g : groups) {
    const double step_h = g.setup().dt * g.d_over_h();
    if (period < step_h)
      throw InputError("flow.replay.file: '" + file + "' spans " + short_number(period) +
                       " h/u_tau, less than one grain step (" + short_number(step_h) + " h/u_tau" +
                       (g.name().empty() ? "" : " in group '" + g.name() + "'") +
                       "); store a longer period (run.snapshot_interval, run.end_time)");
  }

  // All snapshots are kept in memory when they fit in a quarter of it (cheap
  // replays of short stored periods); otherwise two at a time are read in turn.
  FlowState state(grid);
  const double snapshot_bytes =
      12.0 * 8.0 * static_cast<double>(grid.nx + 2) * (grid.ny + 2) * (grid.nz_local + 4);
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  const bool cached = snapshot_bytes * static_cast<double>(times.size()) < 0.25 * memory;
  std::vector<FlowSnapshot> cache;
  auto load = [&](std::size_t n, FlowSnapshot& into) {
    if (foam)
      foam->read(n, fp.bottom, fp.top, world.get(), state);
    else
      read_snapshot(file, static_cast<int>(n), grid, fp.bottom, fp.top, world.get(), state);
    into.capture(state, grid, needs, world.get());
  };
  if (cached)
    for (std::size_t n = 0; n < times.size(); ++n) {
      cache.emplace_back(grid);
      load(n, cache.back());
    }
  FlowSnapshot earlier(grid), later(grid);
  if (!cached) load(0, later);
  const FlowSnapshot* first = cached ? &cache[0] : &later;
  for (auto& g : groups)
    g.release(first, first, times.front(), fp.roughness.height);
  open_output_folder(run.output, {rs.replay_file}); // the stored LES may sit in it
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const fs::path folder = run.groups[i].folder(run.output);
    if (folder != run.output) open_output_folder(folder);
    groups[i].recorder().set_output(folder);
  }

  double end_time = 0.0; // the longest group's, d/u*
  for (const auto& g : groups)
    end_time = std::max(end_time, g.setup().end_time);
  if (world.is_root() && !options.quiet) {
    const GrainGroup& g = groups.front();
    std::fprintf(stderr,
                 "salto: case '%s': %lld grains%s in %zu stored snapshots (%.3f h/u_tau, "
                 "looped%s), d/h = %.4f, dt = %g d/u*\n",
                 scene.name().c_str(), run.grain_count(),
                 groups.size() > 1 ? (" in " + std::to_string(groups.size()) + " groups").c_str()
                                   : "",
                 times.size(), period, cached ? ", in memory" : "", g.d_over_h(), g.setup().dt);
  }
  ProgressReporter progress(world.is_root() && !options.quiet, rs.progress_interval_s, 0, end_time);
  long long cycle = 0;
  int stopped = 0; // the signal that ended the run early
  std::size_t next = 1;
  std::vector<char> active(groups.size(), 1);
  auto any_active = [&] { return std::find(active.begin(), active.end(), 1) != active.end(); };
  for (std::size_t i = 0; i < groups.size(); ++i)
    active[i] = RunClock(groups[i].setup().end_time, rs.steps).fits(0.0, groups[i].setup().dt, 0);
  while (any_active()) {
    if (next == times.size()) { // loop: continue in time from the first snapshot
      next = 1;
      ++cycle;
      for (auto& g : groups)
        g.sampler().set_time_origin(times.front() - static_cast<double>(cycle) * period);
      if (!cached) load(0, later);
    }
    const FlowSnapshot* a = &earlier;
    const FlowSnapshot* b = &later;
    if (cached) {
      a = &cache[next - 1];
      b = &cache[next];
    } else {
      std::swap(earlier, later);
      load(next, later);
    }
    for (std::size_t i = 0; i < groups.size(); ++i) {
      if (!active[i]) continue;
      groups[i].set_levels(a, b);
      active[i] = groups[i].advance_to(times[next], groups[i].setup().end_time, rs.steps);
    }
    ++next;
    const ParticleSystem& lead = *groups.front().system();
    progress.update(lead.steps(), lead.time(), groups.front().setup().dt, 0.0);
    if ((stopped = stop_signal(world)) != 0) break;
  }
  const double wall_s = seconds_since(t_start);
  toml::table groups_t;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    GrainGroup& g = groups[i];
    const fs::path folder = run.groups[i].folder(run.output);
    const auto result =
        g.recorder().finish(*g.system(), folder, g.step_seconds(), g.particle_steps());
    if (!world.is_root()) continue;
    if (g.name().empty()) {
      write_particle_summary(run, options, result, wall_s, g.d_over_h(), stopped);
    } else {
      ParticleRecorder::Result r = result;
      r.particles["d_over_h"] = g.d_over_h();
      write_group_summary(folder, run.groups[i].scene, r, wall_s, stopped);
      groups_t[g.name()] = group_entry(g.name(), r);
      if (!options.quiet) {
        std::fprintf(stderr, "  group %s:\n  ", g.name().c_str());
        print_particle_result(result, folder);
      }
    }
  }
  if (world.is_root() && !groups_t.empty()) {
    toml::table timing;
    timing["wall_s"] = wall_s;
    timing["mpi_ranks"] = world.size();
    toml::table root;
    root["case"] = scene.resolved();
    root["groups"] = groups_t;
    root["timing"] = timing;
    root["status"] = stopped ? std::string("stopped by ") + signal_name(stopped) : "ok";
    write_summary_json(run.output, toml::value(root));
  }
  return stopped ? stopped_exit_code(stopped) : 0;
}

} // namespace salto
