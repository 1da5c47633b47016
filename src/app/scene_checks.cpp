#include "app/scene_checks.hpp"

#include <algorithm>
#include <cstdio>

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "particles/drag.hpp"

namespace salto {

namespace {

void warn(const std::string& text) {
  if (Comm().is_root()) std::fprintf(stderr, "salto: warning: %s\n", text.c_str());
}

// The seeding layer against itself and, in a channel, against its height.
void check_seeding(const GroupRun& g, const PreparedRun& run) {
  const CaseFile& scene = g.scene;
  const ParticleRunSetup& s = g.particles;
  if (s.seed_floor > s.seed_height)
    throw InputError(scene.where("particles.seed_floor") +
                     ": key 'particles.seed_floor' = " + short_number(s.seed_floor) +
                     " d is above particles.seed_height = " + short_number(s.seed_height) +
                     " d: grains start between the two heights, the floor the lower");
  if (!in_channel(run.settings.flow_mode)) return;
  // The channel is 2 h tall; d/h = Re* / Re_tau.
  const double channel_d = 2.0 * scene.real("flow.re_tau") / s.params.re_star();
  if (s.seed_height + 0.5 > channel_d)
    throw InputError(
        scene.where("particles.seed_height") +
        ": key 'particles.seed_height' = " + short_number(s.seed_height) +
        " d puts grains above the channel's top: " + "the channel is " + short_number(channel_d) +
        " d tall (2 h, d/h = " + short_number(s.params.re_star() / scene.real("flow.re_tau")) +
        "), so a grain centre starts at most " + short_number(channel_d - 0.5) +
        " d above the bed");
}

void warn_on_meaning(const GroupRun& g, const PreparedRun& run) {
  const CaseFile& scene = g.scene;
  const ParticleRunSetup& s = g.particles;
  const std::string who = g.name.empty() ? std::string() : "group '" + g.name + "': ";
  const double release = scene.real("particles.release_time");
  if (run.settings.flow_mode == FlowMode::Les && release >= run.settings.end_time)
    warn(who + "particles.release_time = " + short_number(release) +
         " h/u_tau is not before run.end_time = " + short_number(run.settings.end_time) +
         " h/u_tau: the grains are never released");
  const double shields_ratio = scene.real("particles.tau_ratio");
  if (shields_ratio < 1.0 && run.settings.flow_mode != FlowMode::Quiescent)
    warn(who + "particles.tau_ratio = " + short_number(shields_ratio) +
         ": the bed stress is below the threshold of motion (Shields ratio < 1); the grains "
         "move only as far as their launch carries them");
  const double response = grain_response_time(s.params);
  if (s.dt > response)
    warn(who + "particles.dt = " + short_number(s.dt) +
         " d/u* is longer than the grains' response time to the fluid, " + short_number(response) +
         " d/u*: the step cannot follow their drag");
}

// A top-level particles.* key the scene gives that every group sets again.
void warn_on_overridden(const PreparedRun& run) {
  if (!run.scene.has_groups()) return;
  const auto groups = run.scene.groups();
  for (const std::string& key : run.scene.given_keys()) {
    if (key.rfind("particles.", 0) != 0 || key.rfind("particles.group", 0) == 0) continue;
    const bool everywhere = std::all_of(groups.begin(), groups.end(), [&](const auto& g) {
      return std::find(g.keys.begin(), g.keys.end(), key) != g.keys.end();
    });
    if (everywhere)
      warn(run.scene.where(key) + ": key '" + key +
           "' is set by every [[particles.group]] too: its top-level value is used by none");
  }
}

} // namespace

double grain_response_time(const ParticleParams& p) {
  const double settling = settling_speed(p.re_star(), p.tau_star);
  return p.inertia() / p.drag_k(settling);
}

void check_scene_physics(const PreparedRun& run) {
  for (const auto& g : run.groups) {
    check_seeding(g, run);
    warn_on_meaning(g, run);
  }
  warn_on_overridden(run);
}

} // namespace salto
