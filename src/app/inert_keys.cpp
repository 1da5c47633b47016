#include "app/inert_keys.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

#include "core/case_schema.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/openfoam_channel.hpp"

namespace salto {

namespace {

bool set_otherwise(const CaseFile& c, const KeySpec& spec) {
  switch (spec.kind) {
  case KeyKind::Integer:
    return c.integer(spec.key) != spec.default_value.as_integer();
  case KeyKind::Float:
    return c.real(spec.key) != spec.default_value.as_floating();
  case KeyKind::Boolean:
    return c.boolean(spec.key) != spec.default_value.as_boolean();
  case KeyKind::String:
    return c.text(spec.key) != spec.default_value.as_string().str;
  case KeyKind::StringList: {
    std::vector<std::string> def;
    for (const auto& v : spec.default_value.as_array())
      def.push_back(v.as_string().str);
    return c.text_list(spec.key) != def;
  }
  }
  return false;
}

bool starts(const std::string& key, const char* prefix) {
  return key.rfind(prefix, 0) == 0;
}

bool has_force(const CaseFile& c, const std::string& force) {
  for (const auto& f : c.text_list("particles.forces"))
    if (f == force) return true;
  return false;
}

// Why `key` is left out of a scene in flow mode `mode` (empty: it is not).
// The keys a live LES alone reads, then those of a channel (live or
// replayed), of a replay, of the analytic flows; then the keys another
// key's choice makes idle.
std::string flow_key_left_out(const CaseFile& c, const std::string& key, const std::string& mode) {
  const std::string in_mode = "in a " +
                              std::string(mode == "replay"   ? "replay"
                                          : mode == "loglaw" ? "log-law run"
                                          : mode == "les"    ? "live LES"
                                                             : "still-water run") +
                              " (flow.mode = \"" + mode + "\")";
  const bool les = mode == "les", replay = mode == "replay";
  const bool live_only =
      starts(key, "flow.time.") || starts(key, "flow.pressure.") || starts(key, "flow.driving.") ||
      starts(key, "flow.sgs.") || starts(key, "flow.init.") || starts(key, "flow.stats.") ||
      key == "flow.scheme" || key == "flow.roughness.alpha" || key == "run.end_time" ||
      key == "run.history_interval" || key == "run.snapshot_interval" ||
      key == "run.write_fields" || key == "run.seed" || key == "particles.release_time" ||
      key == "particles.two_way";
  if (live_only && !les) return in_mode;
  const bool channel = starts(key, "flow.grid.") || starts(key, "flow.walls.") ||
                       key == "flow.re_tau" || key == "flow.roughness.height" ||
                       key == "particles.interpolation" || key == "particles.sample_precision";
  if (channel && !les && !replay) return in_mode;
  if (starts(key, "flow.replay.") && !replay) return in_mode;
  if (key == "particles.sample_precision" && c.text("particles.interpolation") == "cubic")
    return "with particles.interpolation = \"cubic\" (it reads the double-precision copy)";
  if (key == "flow.walls.top" && replay)
    return in_mode + ": the grains sample the bottom of the stored channel only";
  if (key == "particles.c_l" && mode == "quiescent")
    return in_mode + ": still water has no shear to lift a grain";
  if (key == "particles.basset.integrand" && mode == "quiescent")
    return in_mode + ": in still water the slip's rate is minus the grain's acceleration";
  if ((key == "flow.replay.openfoam_u_tau" || key == "flow.replay.openfoam_h") && replay &&
      !is_openfoam_case(c.text("flow.replay.file")))
    return "when flow.replay.file is salto's snapshots, not an OpenFOAM case";
  if ((key == "particles.lx" || key == "particles.lz") && (les || replay))
    return in_mode + ": the grains' bed is the channel's floor";
  if (key == "particles.end_time" && les) return in_mode + ": the flow's end time ends the run";
  if (starts(key, "particles.bed.") && key != "particles.bed.pocket_angle" &&
      key != "particles.bed.model" && mode != "loglaw")
    return in_mode + ": it shapes the log-law profile only";
  if (!les) return {};
  if ((key == "flow.time.cfl" || key == "flow.time.dt_max") && c.real("flow.time.fixed_dt") > 0.0)
    return "with a fixed step (flow.time.fixed_dt > 0)";
  if (key == "flow.driving.u_bulk" && c.text("flow.driving.mode") != "flow_rate")
    return "unless flow.driving.mode = \"flow_rate\"";
  const std::string sgs = c.text("flow.sgs.model");
  if ((key == "flow.sgs.cs" || key == "flow.sgs.a_plus") && sgs != "smagorinsky")
    return "unless flow.sgs.model = \"smagorinsky\"";
  if (key == "flow.sgs.cw" && sgs != "wale") return "unless flow.sgs.model = \"wale\"";
  if (key == "flow.roughness.alpha" && c.real("flow.roughness.height") <= 0.0)
    return "without a roughness layer (flow.roughness.height = 0)";
  if ((key == "flow.init.amplitude" || key == "run.seed") &&
      c.text("flow.init.type") != "turbulent")
    return "unless flow.init.type = \"turbulent\"";
  if (key == "flow.pressure.petsc_options" && c.text("flow.pressure.solver") != "petsc")
    return "unless flow.pressure.solver = \"petsc\"";
  if (key == "flow.init.file" && c.text("flow.init.type") != "state")
    return "unless flow.init.type = \"state\"";
  return {};
}

// Why a particles.* key is left out of grains that are simulated.
std::string grain_key_left_out(const CaseFile& c, const std::string& key) {
  if (starts(key, "particles.basset.") && !has_force(c, "basset"))
    return "without the Basset force (particles.forces)";
  if (key == "particles.basset.initial_slip" &&
      c.text("particles.basset.on_collision") == "wet_restitution")
    return "with particles.basset.on_collision = \"wet_restitution\"";
  if (key == "particles.magnus.form" && !has_force(c, "magnus"))
    return "without the Magnus force (particles.forces)";
  if (key == "particles.c_l" && !has_force(c, "lift"))
    return "without the lift force (particles.forces)";
  if (key == "particles.c_m" && !has_force(c, "added_mass"))
    return "without added mass (particles.forces)";
  if ((key == "particles.diameter" || key == "particles.nu" || key == "particles.gravity") &&
      c.real("particles.rp") > 0.0)
    return "when particles.rp is given (> 0)";
  return {};
}

} // namespace

std::vector<InertKey> inert_keys(const PreparedRun& run) {
  const CaseFile& c = run.scene;
  const std::string mode = c.text("flow.mode");
  const bool grains = run.grain_count() > 0;
  std::vector<InertKey> out;
  for (const KeySpec& spec : case_schema()) {
    const std::string& key = spec.key;
    const bool particle = starts(key, "particles.");
    // A group's own keys are judged in the group below.
    if (particle && c.has_groups()) continue;
    if (!set_otherwise(c, spec)) continue;
    std::string why = flow_key_left_out(c, key, mode);
    if (why.empty() && particle)
      why = grains ? grain_key_left_out(c, key)
                   : "in a scene without grains (particles.count = 0, no groups)";
    if (!why.empty()) out.push_back({key, why});
  }
  if (!c.has_groups()) return out; // the scene's own grains: judged above
  for (const KeySpec& spec : case_schema()) {
    if (!starts(spec.key, "particles.")) continue;
    // Left out in every group (a key of the scene's [particles] table they
    // share, most often): named once.
    std::vector<InertKey> in_groups;
    for (const GroupRun& g : run.groups) {
      if (!set_otherwise(g.scene, spec)) continue;
      std::string why = flow_key_left_out(g.scene, spec.key, mode);
      if (why.empty()) why = grain_key_left_out(g.scene, spec.key);
      if (!why.empty()) in_groups.push_back({spec.key + " (group " + g.name + ")", why});
    }
    const bool all_alike = in_groups.size() == run.groups.size() && in_groups.size() > 1 &&
                           std::all_of(in_groups.begin(), in_groups.end(), [&](const InertKey& k) {
                             return k.why == in_groups.front().why;
                           });
    if (all_alike)
      out.push_back({spec.key + " (every group)", in_groups.front().why});
    else
      out.insert(out.end(), in_groups.begin(), in_groups.end());
  }
  return out;
}

void warn_inert_keys(const PreparedRun& run) {
  if (!Comm().is_root()) return;
  std::map<std::string, std::string> by_reason; // why -> keys
  std::vector<std::string> order;
  for (const InertKey& k : inert_keys(run)) {
    std::string& keys = by_reason[k.why];
    if (keys.empty()) order.push_back(k.why);
    keys += (keys.empty() ? "" : ", ") + k.key;
  }
  for (const std::string& why : order)
    std::fprintf(stderr, "salto: warning: no effect %s: %s (left out of the run)\n", why.c_str(),
                 by_reason[why].c_str());
}

} // namespace salto
