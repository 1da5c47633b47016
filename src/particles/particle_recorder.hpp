#pragma once
// What a run with grains records, whatever flow they see: dispersion samples
// during the run; at the end jumps.csv, dispersion.csv, results.toml and the
// `particles` and timing tables of summary.json.
#include <mpi.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <toml.hpp>

#include "particles/dispersion.hpp"
#include "particles/jump_statistics.hpp"
#include "particles/layer_statistics.hpp"
#include "particles/particle_system.hpp"

namespace salto {

// A particle run's key results: results.toml holds them, and `salto sweep`'s
// results.csv lists them in this order.
inline constexpr std::array<const char*, 16> kResultColumns = {"H_mean",
                                                               "H_std",
                                                               "L_mean",
                                                               "L_std",
                                                               "up_mean",
                                                               "up_std",
                                                               "jumps",
                                                               "collisions_per_particle",
                                                               "gamma_x_local",
                                                               "gamma_x_inter",
                                                               "gamma_z_local",
                                                               "gamma_z_inter",
                                                               "particle_ns_per_particle_step",
                                                               "u_fluid_1d",
                                                               "u_fluid_2d",
                                                               "up_over_u_hop"};

// What is recorded and how the statistics are taken (particles.stats.*).
struct RecorderParams {
  long long trace_count = 0;     // grains 0..trace_count-1 go to trajectories.csv
  long long discard_jumps = 10;  // first jumps of each grain left out
  double sample_interval = 0.1;  // d/u* between dispersion samples
  int max_lag = 1000;            // longest dispersion lag, samples
  int origin_every = 50;         // samples between dispersion origins
  double local_max = 0.5;        // local range ends at this fraction of the mean jump time
  double intermediate_min = 4.0; // intermediate range starts at this many mean jump times
};

class ParticleRecorder {
public:
  // channel_scale: d/h when the grains live in a channel (particles.h5 is then
  // written in channel coordinates so ParaView shows it over fields.xdmf), else 1.
  ParticleRecorder(const RecorderParams& params, const ParticleRunSetup& setup, MPI_Comm comm,
                   double channel_scale = 1.0);
  void after_step(const ParticleSystem& system); // collective
  // Where trajectories.csv of the traced grains goes (before the first step).
  void set_output(const std::filesystem::path& output);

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

  // What has been sampled so far under `at` in a checkpoint, with the length
  // trajectories.csv had then (grain_checkpoint.cpp); collective. read_state
  // (after set_output) checks trajectories.csv holds that length (InputError
  // if it is shorter, or the record does not fit) and writes nothing;
  // resume_output, once the run holds its folder, cuts the file back to that
  // length and appends from there.
  void write_state(H5File& file, const std::string& at);
  void read_state(H5File& file, const std::string& at);
  void resume_output();

private:
  RecorderParams params_;
  ParticleRunSetup setup_;
  MPI_Comm comm_;
  long long sample_every_;
  DispersionStats dispersion_;
  std::vector<std::uint64_t> ids_;
  std::vector<double> xs_, zs_;
  // Mean fluid velocity profile over the bed, sampled with the dispersion:
  // heights 0, 0.25, ..., 6 d above the crests.
  static constexpr int kProfileHeights = 25;
  static constexpr double kProfileStep = 0.25;
  std::vector<double> fluid_u_sum_ = std::vector<double>(kProfileHeights, 0.0);
  long long fluid_samples_ = 0, samples_seen_ = 0;
  std::uintmax_t resume_trace_bytes_ = 0; // trajectories.csv's length at the checkpoint
  LayerStatistics layer_; // spin and the layer profile, sampled with the fluid profile
  [[nodiscard]] double fluid_u_at(double height) const; // interpolated mean profile
  // The scene's part of summary.json's particles table: count, concentration,
  // grain numbers, clock and forces.
  void add_scene(toml::table& pt, const ParticleSystem& system, long long count) const;
  double channel_scale_;
  long long trace_count_;
  std::ofstream trace_;
  std::string trace_path_ = "trajectories.csv";
};

} // namespace salto
