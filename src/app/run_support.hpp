#pragma once
// What every run shares: the checked scene and its output folder, found
// before any file is written.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/case_file.hpp"
#include "flow/initial_condition.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace salto {

// The flow the grains see (flow.mode), parsed once.
enum class FlowMode { Les, Replay, LogLaw, Quiescent };
FlowMode flow_mode_from_text(const std::string& text); // a schema choice
const char* flow_mode_name(FlowMode mode);             // as the case file spells it
// The modes with a channel grid (a live or a stored LES).
[[nodiscard]] inline bool in_channel(FlowMode mode) {
  return mode == FlowMode::Les || mode == FlowMode::Replay;
}

// The run.* keys and the flow's run-time schedule, read once.
struct RunSettings {
  FlowMode flow_mode = FlowMode::Les;
  long long steps = 0;               // cap on steps
  double end_time = 1e30;            // h/u_tau (flow and live grains)
  double progress_interval_s = 1.0;  // wall seconds between progress lines
  long long checkpoint_interval = 0; // steps (0: at the end only)
  double checkpoint_wall_s = 0.0;    // wall seconds between checkpoints (0: none by the clock)
  long long history_interval = 10;   // steps between history.csv rows (0: none)
  long long snapshot_interval = 0;   // steps between stored snapshots (0: none)
  std::string restart;               // checkpoint to start from
  bool write_fields = true;
  double stats_start = 0.0; // h/u_tau: flow statistics from here
  long long stats_interval = 1;
  InitialCondition init;   // flow.init.* and run.seed
  std::string init_file;   // the checkpoint interpolated for flow.init.type = "state"
  std::string replay_file; // snapshots.h5 of an earlier run (replay)
};
RunSettings run_settings_from_case(const CaseFile& scene);

// One group of grains of a run: a [[particles.group]] of the scene, or the
// scene's own grains (name "", outputs in the run's folder).
struct GroupRun {
  std::string name;
  CaseFile scene; // the scene with the group's particles.* keys
  ParticleRunSetup particles;
  // Where the group's files go: DIR/groups/NAME, or DIR for the scene's own.
  [[nodiscard]] std::filesystem::path folder(const std::filesystem::path& output) const {
    return name.empty() ? output : output / "groups" / name;
  }
};

struct PreparedRun {
  CaseFile scene;
  std::filesystem::path output;
  RunSettings settings;
  ParticleRunSetup particles; // particles.* of the scene, read once
  // The grains the run carries: the scene's groups, else its own grains when
  // particles.count > 0, else none.
  std::vector<GroupRun> groups;
  [[nodiscard]] long long grain_count() const {
    long long n = 0;
    for (const auto& g : groups)
      n += g.particles.count;
    return n;
  }
};

// Loads and checks the scene (throws InputError naming the key); writes nothing.
PreparedRun prepare(const RunOptions& options);
// The same for a scene already loaded (options give the output folder).
PreparedRun prepare_scene(const CaseFile& scene, const RunOptions& options);

int run_flow_case(const PreparedRun& run, const RunOptions& options);
int run_particle_case(const PreparedRun& run, const RunOptions& options);
int run_replay_case(const PreparedRun& run, const RunOptions& options);

// summary.json of a run with grains only (no LES computed), root rank; prints
// the account below unless quiet. d_over_h > 0 is recorded when in a channel.
void write_particle_summary(const PreparedRun& run, const RunOptions& options,
                            const ParticleRecorder::Result& result, double wall_s, double d_over_h,
                            int stopped = 0);

// summary.json of one group of a run, in its folder (root rank): the group's
// scene, its particles and timing tables.
void write_group_summary(const std::filesystem::path& folder, const CaseFile& scene,
                         const ParticleRecorder::Result& result, double wall_s, int stopped);

// A group's entry in the run's summary.json `groups` table: its particles
// table with its timing and folder.
toml::table group_entry(const std::string& name, const ParticleRecorder::Result& result);
// Writes `root` as DIR/summary.json, atomically (root rank).
void write_summary_json(const std::filesystem::path& folder, const toml::value& root);

// The one-paragraph account of the grains at the end of a run (stderr).
void print_particle_result(const ParticleRecorder::Result& r, const std::filesystem::path& output);

} // namespace salto
