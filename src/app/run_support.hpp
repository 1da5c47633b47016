#pragma once
// What every run shares: the checked scene and its output folder, found
// before any file is written.
#include <filesystem>

#include "app/commands.hpp"
#include "core/case_file.hpp"
#include "particles/particle_recorder.hpp"

namespace salto {

struct PreparedRun {
  CaseFile scene;
  std::filesystem::path output;
};

// Loads and checks the scene (throws InputError naming the key); writes nothing.
PreparedRun prepare(const RunOptions& options);

int run_flow_case(const PreparedRun& run, const RunOptions& options);
int run_particle_case(const PreparedRun& run, const RunOptions& options);
int run_replay_case(const PreparedRun& run, const RunOptions& options);

// summary.json of a run with grains only (no LES computed), root rank; prints
// the account below unless quiet. d_over_h > 0 is recorded when in a channel.
void write_particle_summary(const PreparedRun& run, const RunOptions& options,
                            const ParticleRecorder::Result& result, double wall_s, double d_over_h);

// The one-paragraph account of the grains at the end of a run (stderr).
void print_particle_result(const ParticleRecorder::Result& r, const std::filesystem::path& output);

} // namespace salto
