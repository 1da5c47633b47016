// Grains in a stored LES: the snapshots an earlier run wrote (run.snapshot_interval)
// are replayed linearly in time between consecutive ones, looping over the
// stored period when the particle run is longer (the thesis's method). Only two
// snapshots are in memory at a time; no LES is built.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/run_support.hpp"
#include "core/errors.hpp"
#include "core/json_writer.hpp"
#include "core/mpi_comm.hpp"
#include "core/progress.hpp"
#include "core/run_clock.hpp"
#include "core/stop_request.hpp"
#include "coupling/grains_in_flow.hpp"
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
  const std::vector<double> times = snapshot_times(file, grid, world.get(), fp.roughness.height);
  const ParticleRunSetup setup = particle_setup_in_channel(run.particles, grid, fp.re_tau);
  const CouplingParams coupling = coupling_params_from_case(scene);
  const double d_over_h = setup.params.re_star() / fp.re_tau;
  const SampleNeeds needs = sample_needs(setup.params);
  // Stored period (h/u_tau) against one grain step (d/u* -> h/u_tau): a replay
  // loops over the period, so one shorter than a step would never advance.
  const double stored_period = times.back() - times.front();
  if (stored_period < setup.dt * d_over_h)
    throw InputError("flow.replay.file: '" + file + "' spans " + short_number(stored_period) +
                     " h/u_tau, less than one grain step (" + short_number(setup.dt * d_over_h) +
                     " h/u_tau); store a longer period (run.snapshot_interval, run.end_time)");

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
  SnapshotSampler sampler(grid, d_over_h, times.front(), coupling.cubic, fp.roughness.height);
  sampler.set_levels(first, first);
  ParticleSystem system(setup, sampler, world.get());
  system.seed_particles();
  const long long count = setup.count;
  ParticleRecorder recorder(recorder_params_from_case(scene), setup, world.get(), d_over_h);
  recorder.set_output(run.output);
  open_output_folder(run.output, {rs.replay_file}); // the stored LES may sit in it

  const RunClock clock(setup.end_time, rs.steps);
  const double period = times.back() - times.front();
  if (world.is_root() && !options.quiet)
    std::fprintf(stderr,
                 "salto: case '%s': %lld grains in %zu stored snapshots (%.3f h/u_tau, looped%s), "
                 "d/h = %.4f, dt = %g d/u*\n",
                 scene.name().c_str(), count, times.size(), period, cached ? ", in memory" : "",
                 d_over_h, setup.dt);
  ProgressReporter progress(world.is_root() && !options.quiet, rs.progress_interval_s, 0,
                            clock.end_time());
  double step_s = 0.0;
  long long particle_steps = 0, cycle = 0;
  int stopped = 0; // the signal that ended the run early
  std::size_t next = 1;
  while (clock.fits(system.time(), setup.dt, system.steps())) {
    if (next == times.size()) { // loop: continue in time from the first snapshot
      next = 1;
      ++cycle;
      sampler.set_time_origin(times.front() - static_cast<double>(cycle) * period);
      if (!cached) load(0, later);
    }
    if (cached) {
      sampler.set_levels(&cache[next - 1], &cache[next]);
    } else {
      std::swap(earlier, later);
      load(next, later);
      sampler.set_levels(&earlier, &later);
    }
    const double target = std::min(sampler.to_particle_time(times[next]), clock.end_time());
    ++next;
    const auto t0 = std::chrono::steady_clock::now();
    while (RunClock::fits_before(system.time(), setup.dt, target) &&
           system.steps() < clock.max_steps() && !stopped) {
      system.step();
      particle_steps += count;
      recorder.after_step(system);
      stopped = stop_signal(world);
    }
    step_s += seconds_since(t0);
    progress.update(system.steps(), system.time(), setup.dt, 0.0);
    if (stopped) break;
  }
  const auto result = recorder.finish(system, run.output, step_s, particle_steps);
  if (world.is_root())
    write_particle_summary(run, options, result, seconds_since(t_start), d_over_h, stopped);
  return stopped ? stopped_exit_code(stopped) : 0;
}

} // namespace salto
