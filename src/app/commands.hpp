#pragma once
// The subcommands of `salto`. Each returns the process exit code:
// 0 success, 2 bad input, 3 numerical failure, 1 anything else.
#include <string>
#include <vector>

#include "core/case_file.hpp"

namespace salto {

struct RunOptions {
  std::string case_path;
  std::string output_dir; // empty: output/<case name>
  std::vector<std::string> overrides;
  bool quiet = false;
  // The command that runs these options as the shell reads it (`salto run
  // CASE -o DIR --set 'KEY=VALUE' ...`), with `extra` overrides after this
  // run's, and `output` for the folder when not empty.
  [[nodiscard]] std::string command_line(const std::vector<std::string>& extra = {},
                                         const std::string& output = "") const;
};

// TEXT as one shell word: in single quotes unless it needs none.
std::string shell_quoted(const std::string& text);

int run_case(const RunOptions& options);
int check_case(const RunOptions& options);
// As Markdown (docs/case-keys.md), or tab-separated: key, kind, default, min, max, choices.
int print_case_keys(bool tsv = false);
// How `salto sweep` runs the combinations: here, `jobs` at a time (a sweep
// of particle keys over a one-way live LES runs as one LES with a grain group
// per combination, unless `separate`); or one step of a sweep spread over
// machines: `list` prints the members, `member` >= 0 runs that one into
// DIR/run_NNN, `gather` writes DIR/results.csv from the members' folders.
struct SweepOptions {
  int jobs = 1;
  bool separate = false;
  bool list = false;
  long long member = -1;
  bool gather = false;
};
int sweep_case(const RunOptions& options, const SweepOptions& how);
// The values of every combination of the [sweep] table of `scene` (the scene
// `options` loads; none without one), each combination checked as `run` would
// check it (throws InputError).
std::vector<std::vector<std::string>> sweep_combinations(const RunOptions& options,
                                                         const CaseFile& scene);

} // namespace salto
