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
};

int run_case(const RunOptions& options);
int check_case(const RunOptions& options);
// As Markdown (docs/case-keys.md), or tab-separated: key, kind, default, min, max, choices.
int print_case_keys(bool tsv = false);
// A sweep of particle keys over a one-way live LES runs as one LES with a
// grain group per combination, unless `separate`; others run as processes.
int sweep_case(const RunOptions& options, int jobs, bool separate = false);
// The values of every combination of the [sweep] table of `scene` (the scene
// `options` loads; none without one), each combination checked as `run` would
// check it (throws InputError).
std::vector<std::vector<std::string>> sweep_combinations(const RunOptions& options,
                                                         const CaseFile& scene);

} // namespace salto
