#include "app/retry_advice.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace salto {

namespace {

// The overrides of this run but those the retry sets itself.
RunOptions without(const RunOptions& options, const std::vector<std::string>& keys) {
  RunOptions o = options;
  std::erase_if(o.overrides, [&](const std::string& text) {
    const std::string key = text.substr(0, text.find('='));
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  });
  return o;
}

std::string halved(const CaseFile& scene, const std::string& key) {
  return key + "=" + short_number(0.5 * scene.real(key));
}

} // namespace

std::string retry_advice(const PreparedRun& run, const RunOptions& options,
                         const std::string& step_key, const std::string& last_good) {
  const CaseFile& scene = run.scene;
  const bool flow_step = step_key.empty();
  const std::string key =
      !flow_step
          ? step_key
          : (scene.real("flow.time.fixed_dt") > 0.0 ? "flow.time.fixed_dt" : "flow.time.cfl");
  const RunOptions base =
      without(options, {key, "run.restart", "flow.init.type", "flow.init.file"});
  const std::string output = run.output.string();
  const std::string step = halved(scene, key);
  if (flow_step && !last_good.empty())
    return "continue from it with half the step: " +
           base.command_line({"run.restart=\"" + last_good + "\"", step}, output);
  // A case file's own run.restart would clash with a new start.
  std::vector<std::string> fresh;
  if (!scene.text("run.restart").empty()) fresh.emplace_back("run.restart=\"\"");
  if (!flow_step && !last_good.empty() && run.settings.flow_mode == FlowMode::Les) {
    // The grains' step is fixed within a run: a new run from the last good
    // flow, in a folder of its own (this one keeps the failed run's outputs).
    fresh.insert(fresh.end(),
                 {"flow.init.type=\"state\"", "flow.init.file=\"" + last_good + "\"", step});
    return "start a new run from its flow with half the grains' step: " +
           base.command_line(fresh, output + "_retry");
  }
  fresh.push_back(step);
  return "run it again with half the step: " + base.command_line(fresh, output);
}

std::string continue_command(const PreparedRun& run, const RunOptions& options,
                             const std::string& checkpoint) {
  return without(options, {"run.restart"})
      .command_line({"run.restart=\"" + checkpoint + "\""}, run.output.string());
}

} // namespace salto
