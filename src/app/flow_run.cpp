#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/flow_history.hpp"
#include "app/run_support.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "coupling/grains_in_flow.hpp"
#include "coupling/snapshot_file.hpp"

#include "core/json_writer.hpp"
#include "core/mpi_comm.hpp"
#include "core/progress.hpp"
#include "core/run_clock.hpp"
#include "core/stop_request.hpp"
#include "flow/channel_flow.hpp"
#include "flow/flow_output.hpp"
#include "flow/initial_condition.hpp"
#include "flow/projection.hpp"
#include "flow/state_interpolation.hpp"
#include "flow/statistics.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {

toml::value summary_table(const PreparedRun& run, const ChannelFlow& flow,
                          const FlowStatistics& stats, double start_time, double wall_s,
                          double flow_step_s, long long timed_steps) {
  const FlowSummary fs_ = stats.summary(flow);
  const ChannelGrid& g = flow.grid();
  toml::table flow_t;
  flow_t["re_tau"] = fs_.re_tau;
  flow_t["re_tau_wall"] = fs_.re_tau_wall; // the walls' shear alone (below re_tau over a rough bed)
  flow_t["re_tau_nominal"] = flow.params().re_tau;
  flow_t["u_tau"] = fs_.u_tau;
  flow_t["u_bulk_plus"] = fs_.u_bulk_plus;
  flow_t["u_centre_plus"] = fs_.u_centre_plus;
  flow_t["u_bulk_instant"] = flow.bulk_velocity();
  flow_t["dpdx_drive"] = flow.state().dpdx_drive;
  flow_t["steps"] = static_cast<std::int64_t>(flow.state().step);
  flow_t["time"] = flow.state().time;
  flow_t["start_time"] =
      start_time; // of this run: simulated time per wall time is (time - start_time) / flow_step_s
  flow_t["stats_samples"] = static_cast<std::int64_t>(fs_.samples);
  flow_t["averaging_time"] = fs_.averaging_time;
  flow_t["cells"] = static_cast<std::int64_t>(g.cells());
  flow_t["stretching"] = g.stretching;
  flow_t["first_cell_dy_plus"] = g.dyc(0) * flow.params().re_tau;
  flow_t["pressure_iterations_last"] = flow.pressure_solver().last_iterations();
  // What the pressure solve left (round-off for fft, the tolerance for petsc):
  // max |D u| over the cells, u_tau / h.
  flow_t["max_divergence"] = max_abs_divergence(g, flow.state(), flow.comm());
  toml::table timing;
  timing["wall_s"] = wall_s;
  timing["flow_step_s"] = flow_step_s;
  timing["timed_steps"] = static_cast<std::int64_t>(timed_steps);
  timing["mpi_ranks"] = Comm().size();
  timing["flow_ns_per_cell_step"] =
      timed_steps > 0
          ? flow_step_s * 1e9 / (static_cast<double>(g.cells()) * static_cast<double>(timed_steps))
          : 0.0;
  toml::table phases;
  for (const auto& [name, t] : flow.timers().phases())
    phases[name] = t;
  timing["phases_s"] = phases;
  toml::table root;
  root["case"] = run.scene.resolved();
  root["flow"] = flow_t;
  root["timing"] = timing;
  root["status"] = "ok";
  return toml::value(root);
}

} // namespace

int run_flow_case(const PreparedRun& run, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const CaseFile& scene = run.scene;
  const RunSettings& rs = run.settings;
  const Comm world;
  const ChannelGrid grid(grid_spec_from_case(scene), world.rank(), world.size());
  ChannelFlow flow(grid, flow_params_from_case(scene), world.get());
  FlowStatistics stats(grid);

  if (!rs.restart.empty()) {
    read_checkpoint(rs.restart, flow, stats);
    // The checkpoint's averages cover this scene only from flow.stats.start_time
    // on: a continuation onto another scene (a rough wall, another drive) that
    // starts its statistics later begins them afresh.
    if (stats.samples() > 0 && stats.first_time() < rs.stats_start - 1e-9) {
      if (world.is_root() && !options.quiet)
        std::printf("salto: the checkpoint's statistics began at t = %s h/u_tau, before "
                    "flow.stats.start_time = %s: they start afresh\n",
                    short_number(stats.first_time()).c_str(), short_number(rs.stats_start).c_str());
      stats.reset();
    }
  } else if (rs.init.type == "state") {
    interpolate_checkpoint(rs.init_file, flow);
  } else {
    set_initial_condition(flow, rs.init);
  }
  // Input is valid: from here on files are written.
  // A continued run keeps the checkpoint it started from and extends its history.
  std::vector<fs::path> keep;
  if (!rs.restart.empty()) keep = {rs.restart, run.output / "history.csv"};
  open_output_folder(run.output, keep);
  const std::string checkpoint = (run.output / "checkpoint.h5").string();
  FlowHistory history(run.output / "history.csv", rs.history_interval, !rs.restart.empty(),
                      world.is_root());
  // Grains in the live flow, and snapshots for a later replay, when asked for.
  std::optional<GrainsInFlow> grains;
  if (!run.groups.empty()) {
    std::vector<GrainGroupSpec> specs;
    for (const auto& g : run.groups)
      specs.push_back(grain_group_from_case(g.name, g.scene));
    grains.emplace(specs, grid, flow.params().re_tau, world.get());
    for (std::size_t i = 0; i < run.groups.size(); ++i) {
      const fs::path folder = run.groups[i].folder(run.output);
      if (folder != run.output) open_output_folder(folder);
      grains->groups()[i].recorder().set_output(folder);
    }
  }
  if (grains && !rs.restart.empty() && world.is_root())
    std::fprintf(stderr,
                 "salto: warning: checkpoints hold the flow, not the grains: the %lld grains are "
                 "seeded afresh after the restart (t = %.6g h/u_tau) and their jump and dispersion "
                 "statistics count from there\n",
                 run.grain_count(), flow.state().time);
  std::optional<SnapshotWriter> snapshots;
  if (rs.snapshot_interval > 0) {
    snapshots.emplace((run.output / "snapshots.h5").string(), grid, world.get(),
                      flow.params().roughness.height);
    snapshots->write(flow.state());
  }
  if (grains) grains->step(flow);

  const RunClock clock(rs.end_time, rs.steps);
  const double start_time = flow.state().time;
  const bool adaptive_dt = flow.params().fixed_dt <= 0.0;
  ProgressReporter progress(world.is_root() && !options.quiet, rs.progress_interval_s,
                            flow.state().step + rs.steps, rs.end_time);
  if (world.is_root() && !options.quiet)
    std::fprintf(stderr,
                 "salto: case '%s', %d x %d x %d cells on %d rank(s), %s pressure, out %s\n",
                 scene.name().c_str(), grid.nx, grid.ny, grid.nz, world.size(),
                 flow.pressure_solver().name().c_str(), run.output.string().c_str());

  double flow_step_s = 0.0, particle_wall_s = 0.0;
  long long timed_steps = 0, done = 0;
  std::string last_good = rs.restart; // the newest checkpoint on disk
  double last_good_time = flow.state().time;
  int stopped = 0; // the signal that ended the run early
  flow.timers().reset();
  while (clock.running(flow.state().time, done)) {
    const auto t0 = std::chrono::steady_clock::now();
    if (done == 1) flow.timers().reset(); // the first step carries start-up costs
    // The LES step (adaptive steps land exactly on the end time).
    try {
      if (adaptive_dt && clock.has_end_time())
        flow.step_with_dt(clock.landing_step(flow.state().time, flow.stable_dt()));
      else
        flow.step();
    } catch (const NumericalError& e) {
      // Nothing more is written: say where the last good state is.
      throw NumericalError(std::string(e.what()) + "; " +
                           (last_good.empty()
                                ? std::string("no checkpoint was written (run.checkpoint_interval)")
                                : "the last good state, " + last_good +
                                      " (t = " + short_number(last_good_time) +
                                      " h/u_tau), is intact: continue from it with run.restart"));
    }
    if (done >= 1) {
      flow_step_s += seconds_since(t0);
      ++timed_steps;
    }
    ++done;
    const long long step = flow.state().step;
    if (flow.state().time >= rs.stats_start && step % rs.stats_interval == 0) stats.sample(flow);
    history.record(flow);
    if (RunClock::due(step, rs.checkpoint_interval)) {
      write_checkpoint(checkpoint, flow, stats);
      last_good = checkpoint;
      last_good_time = flow.state().time;
    }
    if (snapshots && RunClock::due(step, rs.snapshot_interval)) snapshots->write(flow.state());
    if (grains) {
      ScopedTimer t(particle_wall_s);
      grains->step(flow); // release if due, advance to the flow's time, feed back
    }
    progress.update(step, flow.state().time, flow.last_dt(), flow.last_cfl());
    if ((stopped = stop_signal(world)) != 0) break;
  }
  progress.update(flow.state().step, flow.state().time, flow.last_dt(), flow.last_cfl(), true);

  write_checkpoint(checkpoint, flow, stats);
  if (rs.write_fields)
    write_fields((run.output / "fields.h5").string(), (run.output / "fields.xdmf").string(), flow);
  const double wall_s = seconds_since(t_start);
  toml::value summary =
      summary_table(run, flow, stats, start_time, wall_s, flow_step_s, timed_steps);
  if (stopped) summary.as_table()["status"] = std::string("stopped by ") + signal_name(stopped);
  std::vector<std::pair<std::string, ParticleRecorder::Result>> grain_results;
  if (grains) {
    auto& timing = summary.as_table()["timing"].as_table();
    toml::table groups_t;
    double particle_step_s = 0.0;
    for (std::size_t i = 0; i < grains->groups().size(); ++i) {
      GrainGroup& g = grains->groups()[i];
      if (!g.released()) continue;
      const fs::path folder = run.groups[i].folder(run.output);
      ParticleRecorder::Result r =
          g.recorder().finish(*g.system(), folder, g.step_seconds(), g.particle_steps());
      r.particles["d_over_h"] = g.d_over_h();
      particle_step_s += g.step_seconds();
      if (g.name().empty()) {
        summary.as_table()["particles"] = r.particles;
        for (const auto& [k, v] : r.timing)
          timing[k] = v;
      } else {
        groups_t[g.name()] = group_entry(g.name(), r);
        if (world.is_root())
          write_group_summary(folder, run.groups[i].scene, r, seconds_since(t_start), stopped);
      }
      grain_results.emplace_back(g.name(), std::move(r));
    }
    if (!groups_t.empty()) summary.as_table()["groups"] = groups_t;
    timing["particles_with_sampling_s"] = particle_wall_s;
    timing["particle_step_s_all_groups"] = particle_step_s;
  }
  if (world.is_root()) {
    stats.write_csv((run.output / "profiles.csv").string(), flow);
    write_summary_json(run.output, summary);
    const FlowSummary s = stats.summary(flow);
    if (!options.quiet) {
      std::fprintf(
          stderr,
          "\nsalto: done: %lld steps to t = %.3f h/u_tau in %s\n"
          "  flow:   Re_tau = %.2f (nominal %.0f), U_bulk+ = %.3f, U_centre+ = %.3f\n"
          "          averaged over %.2f h/u_tau (%lld samples)\n"
          "  cost:   %.1f ns/cell/step on %d rank(s); by phase:",
          flow.state().step, flow.state().time, format_duration(wall_s).c_str(), s.re_tau,
          flow.params().re_tau, s.u_bulk_plus, s.u_centre_plus, s.averaging_time, s.samples,
          timed_steps ? flow_step_s * 1e9 / (double(grid.cells()) * double(timed_steps)) : 0.0,
          world.size());
      for (const auto& [name, t] : flow.timers().phases())
        std::fprintf(stderr, " %s %.0f%%,", name.c_str(),
                     flow_step_s > 0 ? 100 * t / flow_step_s : 0);
      std::fprintf(stderr, "\n");
      for (const auto& [name, r] : grain_results) {
        if (!name.empty()) std::fprintf(stderr, "  group %s:\n  ", name.c_str());
        print_particle_result(r, name.empty() ? run.output : run.output / "groups" / name);
      }
      std::fprintf(
          stderr,
          "  output: %s (summary.json, profiles.csv, history.csv, fields.xdmf, checkpoint.h5%s)\n",
          run.output.string().c_str(), grain_results.empty() ? "" : ", jumps.csv, dispersion.csv");
    }
    if (stopped)
      std::fprintf(stderr,
                   "salto: stopped by %s at step %lld, t = %.6g h/u_tau; outputs so far and the "
                   "checkpoint are written: continue with --set 'run.restart=\"%s\"'\n",
                   signal_name(stopped), flow.state().step, flow.state().time, checkpoint.c_str());
  }
  return stopped ? stopped_exit_code(stopped) : 0;
}

} // namespace salto
