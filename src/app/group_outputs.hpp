#pragma once
// What the live-LES and the replay loops do alike for their grain groups:
// build them from the scene, give each its output folder, and at the end
// finish each group's statistics into its files and summary tables.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/run_support.hpp"
#include "coupling/grains_in_flow.hpp"

namespace salto {

// The groups of the run as the coupling builds them (one per GroupRun).
std::vector<GrainGroupSpec> group_specs(const PreparedRun& run);

// Points every group's recorder at its folder (DIR/groups/NAME; the scene's
// own grains write into DIR itself); writes nothing, so a continued run's
// groups can read their state before the run holds its folder.
void point_group_outputs(const PreparedRun& run, std::vector<GrainGroup>& groups);
// Collective, once the run holds its folder: clears every group's folder and
// resumes what a continued run appends to (each group's trajectories).
void open_group_outputs(const PreparedRun& run, std::vector<GrainGroup>& groups);
// What a continued run keeps in its folders: the checkpoint it continues
// from and the files it appends to (history, snapshots, each group's
// trajectories). Empty for a new run.
std::vector<std::filesystem::path> kept_by_continued_run(const PreparedRun& run);

// The released groups at the end of a run, in the run's order.
struct FinishedGroups {
  struct Group {
    std::string name;                // "" for the scene's own grains
    std::filesystem::path folder;    // where its files went
    ParticleRecorder::Result result; // its particles table with d_over_h
  };
  std::vector<Group> results;
  toml::table summary_groups;   // summary.json `groups`: the named groups' entries
  double particle_step_s = 0.0; // the groups' particle steps, summed
};

// Collective: writes each group's jumps, dispersion and results; on the root
// also each named group's summary.json in its folder.
FinishedGroups finish_groups(const PreparedRun& run, std::vector<GrainGroup>& groups, double wall_s,
                             int stopped);

} // namespace salto
