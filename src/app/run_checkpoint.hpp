#pragma once
// What a checkpoint says of the run it came from, beside its flow and its
// grains: the run's case (every key resolved), its rank count, and how far
// its appended outputs had got. A restart (`run.restart`) continues that same
// computation: the record is read before anything is written, and a case that
// changes what is computed is refused naming the key (starting a new run from
// a stored flow is flow.init.type = "state").
#include <cstdint>
#include <string>
#include <vector>

#include "app/run_support.hpp"
#include "core/hdf5_file.hpp"

namespace salto {

struct RunRecord {
  int ranks = 1;
  std::int64_t history_bytes = 0; // history.csv's length (0: none yet)
  long long snapshots = 0;        // snapshots.h5's count
  std::vector<double> loop;       // the run loop's own place (the replay's cycle and interval)
};

// Keys a continued run may change: they schedule outputs and checkpoints, say
// when to stop or report progress, say how the first part started its flow
// (flow.init.*), or bound the flow's step (a smaller one gets a run past a
// blow-up; what follows then differs from the run uninterrupted).
bool may_change_on_restart(const std::string& key);

// Collective.
void write_run_record(H5File& file, const PreparedRun& run, const RunRecord& record);
// Throws InputError naming `path` and the first key whose value differs from
// the checkpoint's (but those above), or when the file holds no run record
// (a checkpoint of a salto before whole-run checkpoints, or not salto's).
RunRecord read_run_record(const std::string& path, const PreparedRun& run);

} // namespace salto
