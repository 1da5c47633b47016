#include "app/run_checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/case_schema.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace {

// Every leaf of a resolved case as KEY -> its TOML text; a table array
// (the [[particles.group]] list) keyed by each entry's name.
void flatten(const toml::value& v, const std::string& key,
             std::map<std::string, std::string>& out) {
  if (v.is_table()) {
    for (const auto& [k, child] : v.as_table())
      flatten(child, key.empty() ? k : key + "." + k, out);
  } else if (v.is_array() && !v.as_array().empty() && v.as_array().front().is_table()) {
    const auto& list = v.as_array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const toml::value& entry = list[i];
      const std::string name = entry.contains("name") && entry.at("name").is_string()
                                   ? entry.at("name").as_string().str
                                   : std::to_string(i);
      flatten(entry, key + "." + name, out);
    }
  } else {
    out[key] = toml::format(v);
  }
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s;
}

} // namespace

bool may_change_on_restart(const std::string& key) {
  static const char* const kSchedule[] = {
      "case.name", "run.end_time", "run.steps", "run.restart", "run.checkpoint_interval",
      "run.checkpoint_wall_interval", "run.history_interval", "run.snapshot_interval",
      "run.progress_interval_s", "run.write_fields", "particles.end_time",
      // The flow's step: a smaller one gets a run past
      // a blow-up (what follows then differs).
      "flow.time.cfl", "flow.time.dt_max", "flow.time.fixed_dt"};
  for (const char* k : kSchedule)
    if (key == k) return true;
  // How the first part started its flow: a restart starts from the checkpoint,
  // and may not name a state as well (so it drops these keys).
  if (key.rfind("flow.init.", 0) == 0) return true;
  // A group's own end time: particles.group.NAME.end_time.
  const std::string group = "particles.group.", end = ".end_time";
  return key.rfind(group, 0) == 0 && key.size() > group.size() + end.size() &&
         key.compare(key.size() - end.size(), end.size(), end) == 0;
}

void write_run_record(H5File& file, const PreparedRun& run, const RunRecord& record) {
  file.write_text("run/case", toml::format(run.scene.resolved()));
  file.write_array("run/outputs",
                   {static_cast<double>(Comm().size()), static_cast<double>(record.history_bytes),
                    static_cast<double>(record.snapshots)});
  file.write_array("run/loop", record.loop);
}

RunRecord read_run_record(const std::string& path, const PreparedRun& run) {
  H5File file(path, H5File::Mode::Read, Comm().get());
  const std::string state_instead = "; to start a new run from its flow, use flow.init.type = "
                                    "\"state\" with flow.init.file = \"" +
                                    path + "\"";
  if (!file.has("run/case"))
    throw InputError(run.scene.where("run.restart") + ": key 'run.restart': '" + path +
                     "' holds no record of its run (a checkpoint of a salto before 0.1.0, which "
                     "kept the flow alone), so it cannot be continued" +
                     state_instead);
  toml::value stored;
  try {
    std::istringstream in(file.read_text("run/case"));
    stored = toml::parse(in, path);
  } catch (const std::exception& e) {
    throw InputError(path + ": its run record is not a case (a corrupt file): " + e.what());
  }
  std::map<std::string, std::string> before, now;
  flatten(stored, "", before);
  flatten(run.scene.resolved(), "", now);
  for (const auto& [key, value] : now) {
    const auto it = before.find(key);
    // A key newer than the checkpoint, at its default, is what the run had.
    const KeySpec* spec = find_key_spec(key);
    if (it == before.end() && spec && trimmed(toml::format(spec->default_value)) == trimmed(value))
      continue;
    const std::string was = it == before.end() ? "(not set)" : trimmed(it->second);
    if (was != trimmed(value) && !may_change_on_restart(key))
      throw InputError(run.scene.where("run.restart") + ": key 'run.restart': '" + path +
                       "' continues a run with " + key + " = " + was + ", and this case has " +
                       trimmed(value) +
                       ": a restart continues the same computation (only end times, output "
                       "and checkpoint schedules and progress may change)" +
                       state_instead);
  }
  for (const auto& [key, value] : before)
    if (!now.contains(key) && !may_change_on_restart(key))
      throw InputError(run.scene.where("run.restart") + ": key 'run.restart': '" + path +
                       "' continues a run with " + key + " = " + trimmed(value) +
                       ", which this case does not have" + state_instead);
  const std::vector<double> outputs = file.read_array("run/outputs");
  const bool counts =
      outputs.size() == 3 && std::all_of(outputs.begin(), outputs.end(), [](double v) {
        return v >= 0.0 && v < 9e15 && v == std::floor(v);
      });
  if (!counts) throw InputError(path + ": 'run/outputs' is not a run record (a corrupt file)");
  RunRecord r;
  r.ranks = static_cast<int>(outputs[0]);
  r.history_bytes = static_cast<std::int64_t>(outputs[1]);
  r.snapshots = static_cast<long long>(outputs[2]);
  r.loop = file.read_array("run/loop");
  return r;
}

} // namespace salto
