// A particle-only run: the grains over the rough bed in an analytic flow
// (log-law mean profile or still water); no LES is built.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/build_info.hpp"
#include "app/group_outputs.hpp"
#include "app/output_folder.hpp"
#include "app/retry_advice.hpp"
#include "app/run_checkpoint.hpp"
#include "app/run_support.hpp"
#include "core/atomic_file.hpp"
#include "core/checkpoint_clock.hpp"
#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/json_writer.hpp"
#include "core/mpi_comm.hpp"
#include "core/progress.hpp"
#include "core/run_clock.hpp"
#include "core/stop_request.hpp"
#include "coupling/analytic_samplers.hpp"
#include "particles/dispersion.hpp"
#include "particles/grain_checkpoint.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<FlowSampler> make_sampler(FlowMode mode, const ParticleRunSetup& s) {
  if (mode == FlowMode::Quiescent) return std::make_unique<QuiescentSampler>();
  return std::make_unique<LogLawSampler>(s.params.re_star(), s.bed_virtual_origin, s.bed_roughness);
}

} // namespace

void write_particle_summary(const PreparedRun& run, const RunOptions& options,
                            const ParticleRecorder::Result& result, double wall_s, double d_over_h,
                            int stopped) {
  ParticleRecorder::Result r = result;
  if (d_over_h > 0.0) r.particles["d_over_h"] = d_over_h;
  write_group_summary(run.output, run.scene, r, wall_s, stopped);
  if (!options.quiet) print_particle_result(result, run.output);
  if (stopped)
    std::fprintf(stderr,
                 "salto: stopped by %s at t = %.6g d/u*; the outputs so far and the checkpoint "
                 "are written; continue with: %s\n",
                 signal_name(stopped), result.particles.at("time").as_floating(),
                 continue_command(run, options, (run.output / "checkpoint.h5").string()).c_str());
}

void write_group_summary(const fs::path& folder, const CaseFile& scene,
                         const ParticleRecorder::Result& result, double wall_s, int stopped) {
  toml::table timing = result.timing;
  timing["wall_s"] = wall_s;
  timing["mpi_ranks"] = Comm().size();
  toml::table root;
  root["case"] = scene.resolved();
  root["particles"] = result.particles;
  root["timing"] = timing;
  root["status"] = stopped ? std::string("stopped by ") + signal_name(stopped) : "ok";
  write_summary_json(folder, toml::value(root));
}

void write_summary_json(const fs::path& folder, const toml::value& root) {
  toml::value with_build = root;
  if (with_build.is_table()) with_build.as_table()["build"] = build_info();
  AtomicFile file(folder / "summary.json");
  write_json(file.stream(), with_build);
  file.stream() << "\n";
  file.commit();
}

toml::table group_entry(const std::string& name, const ParticleRecorder::Result& result) {
  toml::table entry = result.particles;
  entry["timing"] = result.timing;
  entry["folder"] = (fs::path("groups") / name).string();
  return entry;
}

void print_particle_result(const ParticleRecorder::Result& r, const fs::path& output) {
  if (r.jumps.jumps == 0) {
    std::fprintf(stderr,
                 "salto: grains: no jumps kept (of %zu): no jump statistics (null in "
                 "summary.json); %lld grain collisions; outputs in %s\n",
                 r.jumps_total, r.collisions, output.string().c_str());
    return;
  }
  std::fprintf(stderr,
               "salto: grains: %lld jumps kept (of %zu); H/d = %.2f +- %.2f, L/d = %.2f +- %.2f, "
               "u_p/u* = %.2f +- %.2f; %lld grain collisions; %.0f ns/particle/step; outputs in "
               "%s\n",
               r.jumps.jumps, r.jumps_total, r.jumps.height.mean, r.jumps.height.std,
               r.jumps.length.mean, r.jumps.length.std, r.jumps.mean_u.mean, r.jumps.mean_u.std,
               r.collisions, r.ns_per_particle_step, output.string().c_str());
}

namespace {

// A grain-only run's checkpoint: its record, its grains and what they recorded,
// the wall time of the particle steps so far.
void write_particle_checkpoint(const PreparedRun& run, ParticleSystem& system,
                               ParticleRecorder& recorder, double step_s) {
  write_hdf5_atomically((run.output / "checkpoint.h5").string(), Comm().get(), [&](H5File& f) {
    write_run_record(f, run, {});
    f.write_array("grains/0/group", {1.0, 0.0, step_s, 0.0, 0.0, 0.0, 0.0});
    GrainCheckpoint::write(system, f, "grains/0/system");
    recorder.write_state(f, "grains/0/record");
  });
}

// The grains' steps to the end time, with their records and checkpoints;
// returns the signal that stopped them early, or 0.
int step_grains(const PreparedRun& run, const RunOptions& options, ParticleSystem& system,
                ParticleRecorder& recorder, double& step_s) {
  const RunSettings& rs = run.settings;
  const ParticleRunSetup& setup = run.particles;
  const Comm world;
  // The end time counts the steps of the whole run; run.steps caps this one's.
  const long long first_step = system.steps();
  const RunClock clock = RunClock::fixed_steps(
      setup.end_time, setup.dt, first_step + std::min(rs.steps, (1LL << 62) - first_step));
  const long long max_steps = clock.max_steps();
  ProgressReporter progress(world.is_root() && !options.quiet, rs.progress_interval_s, max_steps,
                            1e30);
  if (world.is_root() && !options.quiet)
    std::fprintf(stderr,
                 "salto: case '%s': %lld grains, %s flow, Re* = %.2f, tau* = %.4f, dt = %g d/u*, "
                 "%lld steps on %d rank(s)\n",
                 run.scene.name().c_str(), setup.count, system.flow().name(),
                 setup.params.re_star(), setup.params.tau_star, setup.dt, max_steps, world.size());
  int stopped = 0; // the signal that ended the run early
  CheckpointClock checkpoints(rs.checkpoint_wall_s);
  while (clock.running(system.time(), system.steps())) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      system.step();
    } catch (const NumericalError& e) {
      throw NumericalError(
          std::string(e.what()) + "; " + retry_advice(run, options, e.step_key, ""), e.step_key);
    }
    step_s += seconds_since(t0);
    recorder.after_step(system);
    progress.update(system.steps(), system.time(), setup.dt, 0.0);
    const CheckpointClock::Between now = checkpoints.poll(world);
    if ((stopped = now.stop) != 0) break;
    if (now.checkpoint || RunClock::due(system.steps(), rs.checkpoint_interval)) {
      write_particle_checkpoint(run, system, recorder, step_s);
      checkpoints.written();
    }
  }
  progress.update(system.steps(), system.time(), setup.dt, 0.0, true);
  write_particle_checkpoint(run, system, recorder, step_s);

  return stopped;
}

} // namespace

int run_particle_case(const PreparedRun& run, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const CaseFile& scene = run.scene;
  const RunSettings& rs = run.settings;
  const Comm world;
  const ParticleRunSetup& setup = run.particles;
  const bool continued = !rs.restart.empty();
  if (continued) (void)read_run_record(rs.restart, run); // refuses another computation
  const auto sampler = make_sampler(rs.flow_mode, setup);
  ParticleSystem system(setup, *sampler, world.get());
  if (!continued) system.seed_particles();
  ParticleRecorder recorder(recorder_params_from_case(scene), setup, world.get());
  recorder.set_output(run.output);
  double step_s = 0.0; // wall time of the particle steps, those before a restart included
  if (continued) {
    H5File file(rs.restart, H5File::Mode::Read, world.get());
    GrainCheckpoint::read(system, file, "grains/0/system");
    recorder.read_state(file, "grains/0/record");
    step_s = file.read_array("grains/0/group").at(2);
  }
  // Every input is read and checked: the first write.
  const OutputFolder folder(run.output, kept_by_continued_run(run), options.command_line());
  recorder.resume_output();
  const int stopped = step_grains(run, options, system, recorder, step_s);
  const auto result = recorder.finish(system, run.output, step_s, setup.count * system.steps());
  const double wall_s = seconds_since(t_start);
  if (world.is_root()) write_particle_summary(run, options, result, wall_s, 0.0, stopped);
  return stopped ? stopped_exit_code(stopped) : 0;
}

} // namespace salto
