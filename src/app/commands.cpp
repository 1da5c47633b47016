#include "app/inert_keys.hpp"
#include "app/run_support.hpp"

#include <cstdio>
#include <string>

#include "core/case_schema.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/snapshot_file.hpp"
#include "flow/channel_flow.hpp"

namespace salto {

namespace {
// A default as a reader writes it: 0.1, not its nearest double's 17 digits.
std::string default_text(const toml::value& v) {
  if (!v.is_floating()) return toml::format(v);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v.as_floating());
  std::string text = buf;
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}
} // namespace

std::string shell_quoted(const std::string& text) {
  const bool plain =
      !text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                                              "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-./=+,:@") == std::string::npos;
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string RunOptions::command_line(const std::vector<std::string>& extra,
                                     const std::string& output) const {
  std::string line = "salto run " + shell_quoted(case_path);
  const std::string folder = output.empty() ? output_dir : output;
  if (!folder.empty()) line += " -o " + shell_quoted(folder);
  for (const auto& list : {overrides, extra})
    for (const auto& o : list)
      line += " --set " + shell_quoted(o);
  return line;
}

int print_case_keys(bool tsv) {
  if (tsv) {
    const char* kinds[] = {"integer", "float", "boolean", "string", "string_list"};
    for (const auto& spec : case_schema()) {
      std::string choices;
      for (const auto& c : spec.choices)
        choices += (choices.empty() ? "" : ",") + c;
      std::printf("%s\t%s\t%s\t%.17g\t%.17g\t%s\n", spec.key.c_str(),
                  kinds[static_cast<int>(spec.kind)], default_text(spec.default_value).c_str(),
                  spec.min, spec.max, choices.c_str());
    }
    return 0;
  }
  std::printf("| key | type | default | meaning |\n|---|---|---|---|\n");
  for (const auto& spec : case_schema())
    std::printf("| `%s` | %s | `%s` | %s |\n", spec.key.c_str(), describe_expected(spec).c_str(),
                default_text(spec.default_value).c_str(), spec.doc.c_str());
  return 0;
}

int check_case(const RunOptions& options) {
  // As strong as run and sweep: every sweep combination, the stored LES of a replay.
  const PreparedRun r = prepare(options);
  const std::size_t combinations = sweep_combinations(options, r.scene).size();
  const FlowMode mode = r.settings.flow_mode;
  std::string what =
      std::string(flow_mode_name(mode)) + " flow, " + std::to_string(r.grain_count()) + " grains";
  if (r.scene.has_groups()) what += " in " + std::to_string(r.groups.size()) + " groups";
  if (in_channel(mode)) {
    const GridSpec grid = grid_spec_from_case(r.scene);
    what += ", " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) + " x " +
            std::to_string(grid.nz) + " cells";
    if (mode == FlowMode::Les) what += ", solver " + flow_params_from_case(r.scene).pressure_solver;
    if (mode == FlowMode::Replay) {
      const Comm world;
      const ChannelGrid g(grid, world.rank(), world.size());
      (void)snapshot_times(r.settings.replay_file, g, world.get(),
                           flow_params_from_case(r.scene).roughness.height);
    }
  }
  if (combinations) what += ", " + std::to_string(combinations) + " sweep runs";
  warn_inert_keys(r);
  if (Comm().is_root())
    std::printf("%s: ok (case '%s', %s)\n", options.case_path.c_str(), r.scene.name().c_str(),
                what.c_str());
  return 0;
}

int run_case(const RunOptions& options) {
  const PreparedRun run = prepare(options);
  warn_inert_keys(run);
  switch (run.settings.flow_mode) {
  case FlowMode::Les:
    return run_flow_case(run, options);
  case FlowMode::Replay:
    return run_replay_case(run, options);
  case FlowMode::LogLaw:
  case FlowMode::Quiescent:
    break;
  }
  return run_particle_case(run, options);
}

} // namespace salto
