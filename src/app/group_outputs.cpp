#include "app/group_outputs.hpp"

#include "app/output_folder.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

namespace fs = std::filesystem;

std::vector<GrainGroupSpec> group_specs(const PreparedRun& run) {
  std::vector<GrainGroupSpec> specs;
  for (const auto& g : run.groups)
    specs.push_back(grain_group_from_case(g.name, g.scene));
  return specs;
}

void point_group_outputs(const PreparedRun& run, std::vector<GrainGroup>& groups) {
  for (std::size_t i = 0; i < groups.size(); ++i)
    groups[i].recorder().set_output(run.groups[i].folder(run.output));
}

void open_group_outputs(const PreparedRun& run, std::vector<GrainGroup>& groups) {
  const std::vector<fs::path> keep = kept_by_continued_run(run);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const fs::path folder = run.groups[i].folder(run.output);
    if (folder != run.output) clear_output_folder(folder, keep);
    groups[i].recorder().resume_output();
  }
}

std::vector<fs::path> kept_by_continued_run(const PreparedRun& run) {
  if (run.settings.restart.empty()) return {};
  std::vector<fs::path> files = {run.settings.restart, run.output / "history.csv",
                                 run.output / "snapshots.h5"};
  for (const auto& g : run.groups)
    files.push_back(g.folder(run.output) / "trajectories.csv");
  return files;
}

FinishedGroups finish_groups(const PreparedRun& run, std::vector<GrainGroup>& groups, double wall_s,
                             int stopped) {
  const bool root = Comm().is_root();
  FinishedGroups done;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    GrainGroup& g = groups[i];
    if (!g.released()) continue;
    const fs::path folder = run.groups[i].folder(run.output);
    ParticleRecorder::Result r =
        g.recorder().finish(*g.system(), folder, g.step_seconds(), g.particle_steps());
    r.particles["d_over_h"] = g.d_over_h();
    done.particle_step_s += g.step_seconds();
    if (!g.name().empty()) {
      done.summary_groups[g.name()] = group_entry(g.name(), r);
      if (root) write_group_summary(folder, run.groups[i].scene, r, wall_s, stopped);
    }
    done.results.push_back({g.name(), folder, std::move(r)});
  }
  return done;
}

} // namespace salto
