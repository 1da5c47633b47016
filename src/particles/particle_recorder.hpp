#pragma once
// What a run with grains records, whatever flow they see: dispersion samples
// during the run; at the end jumps.csv, dispersion.csv, results.toml and the
// `particles` and timing tables of summary.json.
#include <mpi.h>

#include <filesystem>
#include <toml.hpp>

#include "core/case_file.hpp"
#include "particles/dispersion.hpp"
#include "particles/jump_statistics.hpp"
#include "particles/particle_system.hpp"

namespace salto {

class ParticleRecorder {
public:
  ParticleRecorder(const CaseFile& scene, const ParticleRunSetup& setup, MPI_Comm comm);
  void after_step(const ParticleSystem& system); // collective

  struct Result {
    toml::table particles, timing; // valid on the root rank
    JumpSummary jumps;
    std::size_t jumps_total = 0;
    long long collisions = 0;
    double ns_per_particle_step = 0.0;
  };
  // Collective; files are written by the root. step_s: wall time of the particle steps.
  Result finish(const ParticleSystem& system, const std::filesystem::path& output, double step_s,
                long long particle_steps);

private:
  const CaseFile& scene_;
  ParticleRunSetup setup_;
  MPI_Comm comm_;
  long long sample_every_;
  DispersionStats dispersion_;
  std::vector<std::uint64_t> ids_;
  std::vector<double> xs_, zs_;
};

} // namespace salto
