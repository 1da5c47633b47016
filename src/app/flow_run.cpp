#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "app/flow_history.hpp"
#include "app/group_outputs.hpp"
#include "app/output_folder.hpp"
#include "app/retry_advice.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_support.hpp"
#include "core/atomic_file.hpp"
#include "core/checkpoint_clock.hpp"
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

// The flow's cost over the timed steps (0 before any).
double ns_per_cell_step(const ChannelGrid& g, double flow_step_s, long long timed_steps) {
  return timed_steps > 0 ? flow_step_s * 1e9 /
                               (static_cast<double>(g.cells()) * static_cast<double>(timed_steps))
                         : 0.0;
}

toml::value summary_table(const PreparedRun& run, const ChannelFlow& flow,
                          const FlowStatistics& stats, double start_time, double wall_s,
                          double flow_step_s, long long timed_steps) {
  const FlowSummary fs_ = stats.summary(flow);
  const ChannelGrid& g = flow.grid();
  toml::table flow_t;
  flow_t["re_tau"] = fs_.re_tau;
  flow_t["re_tau_wall"] = fs_.re_tau_wall; // the walls' shear alone (below re_tau over a rough bed)
  flow_t["re_tau_nominal"] = flow.params().re_tau;
  flow_t["scheme"] = xz_scheme_name(flow.params().scheme);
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
  flow_t["max_divergence"] = flow.max_divergence();
  toml::table timing;
  timing["wall_s"] = wall_s;
  timing["flow_step_s"] = flow_step_s;
  timing["timed_steps"] = static_cast<std::int64_t>(timed_steps);
  timing["mpi_ranks"] = Comm().size();
  timing["flow_ns_per_cell_step"] = ns_per_cell_step(g, flow_step_s, timed_steps);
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

// What a run has to say of the flow at its end (stderr, root rank).
void print_flow_report(const ChannelFlow& flow, const FlowStatistics& stats, double wall_s,
                       double flow_step_s, long long timed_steps) {
  const FlowSummary s = stats.summary(flow);
  std::fprintf(stderr,
               "\nsalto: done: %lld steps to t = %.3f h/u_tau in %s\n"
               "  flow:   Re_tau = %.2f (nominal %.0f), U_bulk+ = %.3f, U_centre+ = %.3f\n"
               "          averaged over %.2f h/u_tau (%lld samples)\n"
               "  cost:   %.1f ns/cell/step on %d rank(s); by phase:",
               flow.state().step, flow.state().time, format_duration(wall_s).c_str(), s.re_tau,
               flow.params().re_tau, s.u_bulk_plus, s.u_centre_plus, s.averaging_time, s.samples,
               ns_per_cell_step(flow.grid(), flow_step_s, timed_steps), Comm().size());
  for (const auto& [name, t] : flow.timers().phases())
    std::fprintf(stderr, " %s %.0f%%,", name.c_str(), flow_step_s > 0 ? 100 * t / flow_step_s : 0);
  std::fprintf(stderr, "\n");
}

// Where a run stands between steps: what the loop counts and what it keeps
// for its messages.
struct FlowLoopState {
  double flow_step_s = 0.0;     // wall time of the timed flow steps
  double particle_wall_s = 0.0; // wall time of the grains, sampling included
  long long timed_steps = 0;    // steps after the first (which carries start-up costs)
  long long done = 0;           // steps of this run
  std::string last_good;        // the newest checkpoint on disk
  double last_good_time = 0.0;  // its time, h/u_tau
  int stopped = 0;              // the signal that ended the run early
};

// One live LES run: the flow, its statistics and outputs, and the grain
// groups it carries.
class FlowRun {
public:
  FlowRun(const PreparedRun& run, const RunOptions& options)
      : run_(run), options_(options), rs_(run.settings),
        record_(rs_.restart.empty() ? RunRecord{} : read_run_record(rs_.restart, run)),
        grid_(grid_spec_from_case(run.scene), world_.rank(), world_.size()),
        flow_(grid_, flow_params_from_case(run.scene), world_.get()), stats_(grid_),
        clock_(rs_.end_time, rs_.steps), checkpoints_(rs_.checkpoint_wall_s) {}

  int run() {
    start_flow();
    start_grains();
    if (rs_.snapshot_interval > 0 && record_.snapshots > 0)
      check_snapshots_to_continue(snapshot_path(), record_.snapshots, world_.get());
    open_outputs(); // every input is read and checked: the first write
    loop();
    return finish();
  }

private:
  bool talks() const { return world_.is_root() && !options_.quiet; }

  // From a checkpoint of this same run (its case was checked against this
  // one when record_ was read), a state on any grid, or the initial condition.
  void start_flow() {
    if (!rs_.restart.empty()) {
      read_checkpoint(rs_.restart, flow_, stats_);
    } else if (rs_.init.type == "state") {
      interpolate_checkpoint(rs_.init_file, flow_);
    } else {
      set_initial_condition(flow_, rs_.init);
    }
    loop_.last_good = rs_.restart;
    loop_.last_good_time = flow_.state().time;
    start_time_ = flow_.state().time;
  }

  // The grain groups: those due at the start released (seeded, not yet
  // stepped), or a continued run's grains from its checkpoint; nothing is
  // written yet.
  void start_grains() {
    if (run_.groups.empty()) return;
    grains_.emplace(group_specs(run_), grid_, flow_.params().re_tau, world_.get());
    point_group_outputs(run_, grains_->groups());
    if (rs_.restart.empty()) {
      grains_->step(flow_); // releases the groups due now: their memory is taken here
      return;
    }
    H5File file(rs_.restart, H5File::Mode::Read, world_.get());
    grains_->read_state(file, flow_);
  }

  // From here on files are written. A continued run keeps the checkpoint it
  // started from and continues its appended outputs from the checkpoint's
  // moment (what a killed run wrote after it is dropped).
  void open_outputs() {
    std::vector<fs::path> keep = kept_by_continued_run(run_);
    if (rs_.init.type == "state") keep.emplace_back(rs_.init_file); // an input may sit there
    folder_.emplace(run_.output, keep, options_.command_line());
    history_.emplace(run_.output / "history.csv", rs_.history_interval, record_.history_bytes,
                     world_.is_root());
    if (grains_) open_group_outputs(run_, grains_->groups());
    if (rs_.snapshot_interval > 0) {
      if (record_.snapshots > 0) {
        snapshots_.emplace(snapshot_path(), grid_, world_.get(), record_.snapshots);
      } else {
        snapshots_.emplace(snapshot_path(), grid_, world_.get(), flow_.params().roughness.height);
        snapshots_->write(flow_.state());
      }
    }
    if (talks())
      std::fprintf(stderr,
                   "salto: case '%s', %d x %d x %d cells on %d rank(s), %s x-z, %s pressure, "
                   "out %s\n",
                   run_.scene.name().c_str(), grid_.nx, grid_.ny, grid_.nz, world_.size(),
                   xz_scheme_name(flow_.params().scheme), flow_.pressure_solver().name().c_str(),
                   run_.output.string().c_str());
  }

  void loop() {
    ProgressReporter progress(talks(), rs_.progress_interval_s, flow_.state().step + rs_.steps,
                              rs_.end_time);
    flow_.timers().reset();
    while (clock_.running(flow_.state().time, loop_.done)) {
      const auto t0 = std::chrono::steady_clock::now();
      if (loop_.done == 1) flow_.timers().reset(); // the first step carries start-up costs
      step_flow();
      if (loop_.done >= 1) {
        loop_.flow_step_s += seconds_since(t0);
        ++loop_.timed_steps;
      }
      ++loop_.done;
      after_step();
      progress.update(flow_.state().step, flow_.state().time, flow_.last_dt(), flow_.last_cfl());
      const CheckpointClock::Between now = checkpoints_.poll(world_);
      if ((loop_.stopped = now.stop) != 0) break; // finish() writes the checkpoint
      if (now.checkpoint) checkpoint();
    }
    progress.update(flow_.state().step, flow_.state().time, flow_.last_dt(), flow_.last_cfl(),
                    true);
  }

  // The LES step; adaptive steps land exactly on the end time.
  void step_flow() {
    try {
      if (flow_.params().fixed_dt <= 0.0 && clock_.has_end_time())
        flow_.step_with_dt(clock_.landing_step(flow_.state().time, flow_.stable_dt()));
      else
        flow_.step();
    } catch (const NumericalError& e) {
      fail_numerically(e);
    }
  }

  // Nothing more is written: say where the last good state is (a checkpoint
  // is written only when finite, and a restart's state was refused if not),
  // and the command that goes on from it.
  [[noreturn]] void fail_numerically(const NumericalError& e) const {
    const std::string advice = retry_advice(run_, options_, e.step_key, loop_.last_good);
    throw NumericalError(std::string(e.what()) + "; " +
                             (loop_.last_good.empty()
                                  ? "no checkpoint was written (run.checkpoint_interval); " + advice
                                  : "the last good state, " + loop_.last_good +
                                        " (t = " + short_number(loop_.last_good_time) +
                                        " h/u_tau), is intact; " + advice),
                         e.step_key);
  }

  // The whole run at the end of a step: flow, statistics, grains and where
  // the appended outputs stood.
  void checkpoint() {
    RunRecord record;
    record.history_bytes = history_->bytes();
    record.snapshots = snapshots_ ? snapshots_->count() : 0;
    try {
      write_checkpoint(checkpoint_path(), flow_, stats_, [&](H5File& f) {
        write_run_record(f, run_, record);
        if (grains_) grains_->write_state(f);
      });
    } catch (const NumericalError& e) {
      fail_numerically(e);
    }
    checkpoints_.written();
    loop_.last_good = checkpoint_path();
    loop_.last_good_time = flow_.state().time;
  }

  // Statistics, history and snapshot when due; the grains; then the
  // checkpoint, which so holds grains that have reached the flow's time.
  void after_step() {
    const long long step = flow_.state().step;
    if (flow_.state().time >= rs_.stats_start && step % rs_.stats_interval == 0)
      stats_.sample(flow_);
    history_->record(flow_);
    if (snapshots_ && RunClock::due(step, rs_.snapshot_interval)) snapshots_->write(flow_.state());
    if (grains_) try {
        ScopedTimer t(loop_.particle_wall_s);
        grains_->step(flow_); // release if due, advance to the flow's time, feed back
      } catch (const NumericalError& e) {
        fail_numerically(e);
      }
    if (RunClock::due(step, rs_.checkpoint_interval)) checkpoint();
  }

  [[nodiscard]] std::string checkpoint_path() const {
    return (run_.output / "checkpoint.h5").string();
  }
  [[nodiscard]] std::string snapshot_path() const {
    return (run_.output / "snapshots.h5").string();
  }

  int finish() {
    checkpoint();
    if (rs_.write_fields)
      write_fields((run_.output / "fields.h5").string(), (run_.output / "fields.xdmf").string(),
                   flow_);
    const double wall_s = seconds_since(t_start_);
    toml::value summary = summary_table(run_, flow_, stats_, start_time_, wall_s, loop_.flow_step_s,
                                        loop_.timed_steps);
    const int stopped = loop_.stopped;
    if (stopped) summary.as_table()["status"] = std::string("stopped by ") + signal_name(stopped);
    FinishedGroups groups;
    if (grains_) {
      groups = finish_groups(run_, grains_->groups(), wall_s, stopped);
      add_grains_to_summary(groups, summary);
    }
    if (world_.is_root()) {
      stats_.write_csv((run_.output / "profiles.csv").string(), flow_);
      write_summary_json(run_.output, summary);
      if (!options_.quiet) report(groups, wall_s);
      if (stopped)
        std::fprintf(stderr,
                     "salto: stopped by %s at step %lld, t = %.6g h/u_tau; outputs so far and the "
                     "checkpoint are written; continue with: %s\n",
                     signal_name(stopped), flow_.state().step, flow_.state().time,
                     continue_command(run_, options_, checkpoint_path()).c_str());
    }
    return stopped ? stopped_exit_code(stopped) : 0;
  }

  // The scene's own grains go in summary.json's `particles`, the named groups in `groups`.
  void add_grains_to_summary(const FinishedGroups& groups, toml::value& summary) const {
    auto& timing = summary.as_table()["timing"].as_table();
    for (const auto& [name, folder, r] : groups.results)
      if (name.empty()) {
        summary.as_table()["particles"] = r.particles;
        for (const auto& [k, v] : r.timing)
          timing[k] = v;
      }
    if (!groups.summary_groups.empty()) summary.as_table()["groups"] = groups.summary_groups;
    timing["particles_with_sampling_s"] = loop_.particle_wall_s;
    timing["particle_step_s_all_groups"] = groups.particle_step_s;
  }

  void report(const FinishedGroups& groups, double wall_s) const {
    print_flow_report(flow_, stats_, wall_s, loop_.flow_step_s, loop_.timed_steps);
    for (const auto& [name, folder, r] : groups.results) {
      if (!name.empty()) std::fprintf(stderr, "  group %s:\n  ", name.c_str());
      print_particle_result(r, folder);
    }
    std::fprintf(
        stderr,
        "  output: %s (summary.json, profiles.csv, history.csv, fields.xdmf, checkpoint.h5%s)\n",
        run_.output.string().c_str(), groups.results.empty() ? "" : ", jumps.csv, dispersion.csv");
  }

  const std::chrono::steady_clock::time_point t_start_ = std::chrono::steady_clock::now();
  const PreparedRun& run_;
  const RunOptions& options_;
  const RunSettings& rs_;
  const Comm world_;
  const RunRecord record_; // of the run a restart continues (empty: a new run)
  const ChannelGrid grid_;
  ChannelFlow flow_;
  FlowStatistics stats_;
  const RunClock clock_;
  CheckpointClock checkpoints_;
  double start_time_ = 0.0;            // h/u_tau, the flow's time when this run began
  std::optional<OutputFolder> folder_; // held from the first write to the end
  std::optional<FlowHistory> history_;
  std::optional<GrainsInFlow> grains_;
  std::optional<SnapshotWriter> snapshots_;
  FlowLoopState loop_;
};

} // namespace

int run_flow_case(const PreparedRun& run, const RunOptions& options) {
  return FlowRun(run, options).run();
}

} // namespace salto
