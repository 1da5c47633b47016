// A particle-only run: the grains over the rough bed in an analytic flow
// (log-law mean profile or still water); no LES is built.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/run_support.hpp"
#include "core/json_writer.hpp"
#include "core/mpi_comm.hpp"
#include "core/progress.hpp"
#include "coupling/analytic_samplers.hpp"
#include "particles/dispersion.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<FlowSampler> make_sampler(const CaseFile& scene, const ParticleParams& p) {
  if (scene.text("flow.mode") == "quiescent") return std::make_unique<QuiescentSampler>();
  return std::make_unique<LogLawSampler>(p.re_star(), scene.real("particles.bed.virtual_origin"));
}

void write_dispersion_csv(const std::string& path, const DispersionStats::Curve& c) {
  std::ofstream out(path);
  out << "lag,var_x,var_z\n";
  out.precision(9);
  for (std::size_t i = 0; i < c.lag.size(); ++i)
    out << c.lag[i] << ',' << c.var_x[i] << ',' << c.var_z[i] << '\n';
}

} // namespace

int run_particle_case(const PreparedRun& run, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  const CaseFile& scene = run.scene;
  const Comm world;
  const ParticleRunSetup setup = particle_setup_from_case(scene);
  const auto sampler = make_sampler(scene, setup.params);
  ParticleSystem system(setup, *sampler, world.get());
  const long long count = scene.integer("particles.count");
  system.seed_particles(count, scene.real("particles.seed_height"));
  if (world.is_root()) fs::create_directories(run.output);
  world.barrier();

  const double end_time = scene.real("particles.end_time");
  const long long max_steps = std::min<long long>(
      scene.integer("run.steps"), static_cast<long long>(std::llround(end_time / setup.dt)));
  const double sample_interval = scene.real("particles.stats.sample_interval");
  const long long sample_every = std::max<long long>(1, std::llround(sample_interval / setup.dt));
  DispersionStats dispersion(static_cast<double>(sample_every) * setup.dt,
                             static_cast<int>(scene.integer("particles.stats.origin_every")),
                             static_cast<int>(scene.integer("particles.stats.max_lag")));
  ProgressReporter progress(world.is_root() && !options.quiet,
                            scene.real("run.progress_interval_s"), max_steps, 1e30);
  if (world.is_root() && !options.quiet)
    std::fprintf(stderr,
                 "salto: case '%s': %lld grains, %s flow, Re* = %.2f, tau* = %.4f, dt = %g d/u*, "
                 "%lld steps on %d rank(s)\n",
                 scene.name().c_str(), count, sampler->name(), setup.params.re_star(),
                 setup.params.tau_star, setup.dt, max_steps, world.size());
  double step_s = 0.0;
  std::vector<std::uint64_t> ids;
  std::vector<double> xs, zs;
  for (long long n = 0; n < max_steps; ++n) {
    const auto t0 = std::chrono::steady_clock::now();
    system.step();
    step_s += seconds_since(t0);
    if (system.steps() % sample_every == 0) {
      system.gather_positions(ids, xs, zs);
      if (world.is_root()) dispersion.sample(ids, xs, zs);
    }
    progress.update(system.steps(), system.time(), setup.dt, 0.0);
  }
  progress.update(system.steps(), system.time(), setup.dt, 0.0, true);

  const std::vector<Jump> jumps = system.gather_jumps();
  const ParticleSystem::Counters counters = system.counters();
  const double wall_s = seconds_since(t_start);
  if (!world.is_root()) return 0;

  const JumpSummary js = summarise_jumps(jumps, scene.integer("particles.stats.discard_jumps"));
  const DispersionStats::Curve curve = dispersion.curve();
  const double hop = js.duration.mean > 0 ? js.duration.mean : 1.0;
  const double t_end = curve.lag.empty() ? 0.0 : curve.lag.back();
  const double local_max = scene.real("particles.stats.local_max") * hop;
  const double inter_min = scene.real("particles.stats.intermediate_min") * hop;
  const auto fx_l = DispersionStats::fit(curve, false, 0.0, local_max);
  const auto fz_l = DispersionStats::fit(curve, true, 0.0, local_max);
  const auto fx_i = DispersionStats::fit(curve, false, inter_min, t_end);
  const auto fz_i = DispersionStats::fit(curve, true, inter_min, t_end);

  write_jumps_csv((run.output / "jumps.csv").string(), jumps);
  write_dispersion_csv((run.output / "dispersion.csv").string(), curve);

  const double particle_steps = static_cast<double>(count) * static_cast<double>(max_steps);
  toml::table pt;
  pt["count"] = count;
  pt["re_star"] = setup.params.re_star();
  pt["rp"] = setup.params.rp;
  pt["tau_star"] = setup.params.tau_star;
  pt["time"] = system.time();
  pt["steps"] = system.steps();
  pt["forces"] = [&] {
    toml::array a;
    for (const auto& f : setup.params.forces.names())
      a.push_back(f);
    return a;
  }();
  pt["jumps"] = js.jumps;
  pt["jumps_total"] = static_cast<std::int64_t>(jumps.size());
  pt["H_mean"] = js.height.mean;
  pt["H_std"] = js.height.std;
  pt["L_mean"] = js.length.mean;
  pt["L_std"] = js.length.std;
  pt["up_mean"] = js.mean_u.mean;
  pt["up_std"] = js.mean_u.std;
  pt["jump_duration_mean"] = js.duration.mean;
  pt["bed_impacts"] = counters.bed_impacts;
  pt["double_collisions"] = counters.double_collisions;
  pt["rest_events"] = counters.rest_events;
  pt["particle_collisions"] = counters.particle_collisions;
  pt["collisions_per_particle"] =
      count > 0
          ? 2.0 * static_cast<double>(counters.particle_collisions) / static_cast<double>(count)
          : 0.0;
  pt["gamma_x_local"] = fx_l.gamma;
  pt["gamma_z_local"] = fz_l.gamma;
  pt["gamma_x_inter"] = fx_i.gamma;
  pt["gamma_z_inter"] = fz_i.gamma;
  pt["local_range"] = toml::array{0.0, local_max};
  pt["intermediate_range"] = toml::array{inter_min, t_end};
  toml::table timing;
  timing["wall_s"] = wall_s;
  timing["particle_step_s"] = step_s;
  timing["mpi_ranks"] = world.size();
  timing["particle_ns_per_particle_step"] =
      particle_steps > 0 ? step_s * 1e9 / particle_steps : 0.0;
  toml::table phases;
  for (const auto& [name, t] : system.timers().phases())
    phases[name] = t;
  timing["phases_s"] = phases;
  toml::table root;
  root["case"] = scene.resolved();
  root["particles"] = pt;
  root["timing"] = timing;
  root["status"] = "ok";
  std::ofstream out(run.output / "summary.json");
  write_json(out, toml::value(root));
  out << "\n";
  // The key results again as flat TOML, for `salto sweep` to gather.
  toml::table flat;
  for (const char* k : {"H_mean", "H_std", "L_mean", "L_std", "up_mean", "up_std", "jumps",
                        "collisions_per_particle", "gamma_x_local", "gamma_x_inter",
                        "gamma_z_local", "gamma_z_inter"})
    flat[k] = pt.at(k);
  flat["particle_ns_per_particle_step"] = timing.at("particle_ns_per_particle_step");
  std::ofstream res(run.output / "results.toml");
  res << toml::value(flat);
  if (!options.quiet)
    std::fprintf(
        stderr,
        "salto: done: %lld jumps kept (of %zu); H/d = %.2f +- %.2f, L/d = %.2f +- %.2f, "
        "u_p/u* = %.2f +- %.2f; %lld grain collisions; %.0f ns/particle/step; outputs in %s\n",
        js.jumps, jumps.size(), js.height.mean, js.height.std, js.length.mean, js.length.std,
        js.mean_u.mean, js.mean_u.std, counters.particle_collisions,
        particle_steps > 0 ? step_s * 1e9 / particle_steps : 0.0, run.output.string().c_str());
  return 0;
}

} // namespace salto
