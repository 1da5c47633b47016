#include "particles/particle_recorder.hpp"

#include <cmath>
#include <fstream>

#include "core/mpi_comm.hpp"

namespace salto {

namespace fs = std::filesystem;

namespace {
void write_dispersion_csv(const std::string& path, const DispersionStats::Curve& c) {
  std::ofstream out(path);
  out << "lag,var_x,var_z\n";
  out.precision(9);
  for (std::size_t i = 0; i < c.lag.size(); ++i)
    out << c.lag[i] << ',' << c.var_x[i] << ',' << c.var_z[i] << '\n';
}

long long sample_steps(const CaseFile& scene, double dt) {
  return std::max<long long>(1, std::llround(scene.real("particles.stats.sample_interval") / dt));
}
} // namespace

ParticleRecorder::ParticleRecorder(const CaseFile& scene, const ParticleRunSetup& setup,
                                   MPI_Comm comm)
    : scene_(scene), setup_(setup), comm_(comm), sample_every_(sample_steps(scene, setup.dt)),
      dispersion_(static_cast<double>(sample_every_) * setup.dt,
                  static_cast<int>(scene.integer("particles.stats.origin_every")),
                  static_cast<int>(scene.integer("particles.stats.max_lag"))) {}

void ParticleRecorder::after_step(const ParticleSystem& system) {
  if (system.steps() % sample_every_ != 0) return;
  system.gather_positions(ids_, xs_, zs_);
  if (Comm(comm_).is_root()) dispersion_.sample(ids_, xs_, zs_);
}

ParticleRecorder::Result ParticleRecorder::finish(const ParticleSystem& system,
                                                  const fs::path& output, double step_s,
                                                  long long particle_steps) {
  Result r;
  const std::vector<Jump> jumps = system.gather_jumps();
  const ParticleSystem::Counters counters = system.counters();
  const long long count = system.global_count();
  r.collisions = counters.particle_collisions;
  r.ns_per_particle_step =
      particle_steps > 0 ? step_s * 1e9 / static_cast<double>(particle_steps) : 0.0;
  if (!Comm(comm_).is_root()) return r;

  const JumpSummary js = summarise_jumps(jumps, scene_.integer("particles.stats.discard_jumps"));
  r.jumps = js;
  r.jumps_total = jumps.size();
  const DispersionStats::Curve curve = dispersion_.curve();
  const double hop = js.duration.mean > 0 ? js.duration.mean : 1.0;
  const double t_end = curve.lag.empty() ? 0.0 : curve.lag.back();
  const double local_max = scene_.real("particles.stats.local_max") * hop;
  const double inter_min = scene_.real("particles.stats.intermediate_min") * hop;
  const auto fx_l = DispersionStats::fit(curve, false, 0.0, local_max);
  const auto fz_l = DispersionStats::fit(curve, true, 0.0, local_max);
  const auto fx_i = DispersionStats::fit(curve, false, inter_min, t_end);
  const auto fz_i = DispersionStats::fit(curve, true, inter_min, t_end);
  write_jumps_csv((output / "jumps.csv").string(), jumps);
  write_dispersion_csv((output / "dispersion.csv").string(), curve);

  toml::table& pt = r.particles;
  pt["count"] = count;
  pt["re_star"] = setup_.params.re_star();
  pt["rp"] = setup_.params.rp;
  pt["tau_star"] = setup_.params.tau_star;
  pt["time"] = system.time();
  pt["steps"] = system.steps();
  toml::array forces;
  for (const auto& f : setup_.params.forces.names()) forces.push_back(f);
  pt["forces"] = forces;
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
      count > 0 ? static_cast<double>(counters.particle_collisions) / static_cast<double>(count)
                : 0.0;
  pt["gamma_x_local"] = fx_l.gamma;
  pt["gamma_z_local"] = fz_l.gamma;
  pt["gamma_x_inter"] = fx_i.gamma;
  pt["gamma_z_inter"] = fz_i.gamma;
  pt["local_range"] = toml::array{0.0, local_max};
  pt["intermediate_range"] = toml::array{inter_min, t_end};
  r.timing["particle_step_s"] = step_s;
  r.timing["particle_ns_per_particle_step"] = r.ns_per_particle_step;
  toml::table phases;
  for (const auto& [name, t] : system.timers().phases()) phases[name] = t;
  r.timing["particle_phases_s"] = phases;

  // The key results again as flat TOML, for `salto sweep` to gather.
  toml::table flat;
  for (const char* k : {"H_mean", "H_std", "L_mean", "L_std", "up_mean", "up_std", "jumps",
                        "collisions_per_particle", "gamma_x_local", "gamma_x_inter",
                        "gamma_z_local", "gamma_z_inter"})
    flat[k] = pt.at(k);
  flat["particle_ns_per_particle_step"] = r.ns_per_particle_step;
  std::ofstream res(output / "results.toml");
  res << toml::value(flat);
  return r;
}

} // namespace salto
