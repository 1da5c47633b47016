#pragma once
// The commands a run's messages give, each one that runs as written. What a
// run that failed numerically (exit 3) tells its user to type: with the step that failed halved.
// The flow's step continues the run from its last good checkpoint (a restart may change it); the
// grains' step cannot change within a run, so a new run starts from the last good flow
// (flow.init.type = "state"), or afresh without an LES.
#include <string>

#include "app/run_support.hpp"

namespace salto {

// `step_key`: the key to halve ("" for the flow's own step: fixed_dt when set,
// else the CFL number); `last_good`: the newest checkpoint ("" when none).
std::string retry_advice(const PreparedRun& run, const RunOptions& options,
                         const std::string& step_key, const std::string& last_good);

// The command that continues this run from `checkpoint`, as it ran.
std::string continue_command(const PreparedRun& run, const RunOptions& options,
                             const std::string& checkpoint);

} // namespace salto
