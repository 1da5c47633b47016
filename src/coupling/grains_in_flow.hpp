#pragma once
// Grains in the live LES, in one process. One coupled step:
//   1. the LES advances one step dt_f (flow/channel_flow.cpp: RK3 with a
//      projection per substep);
//   2. grains_in_flow.step(flow):
//      a. release-if-due: once the flow passes particles.release_time the
//         grains are seeded (and nothing else happens this step);
//      b. the new velocity is captured as the later of two time levels
//         (FlowLevels: it overwrites the earlier one; only the rows up to
//         8 d above the highest grain);
//      c. advance-to(t): the grains take their own steps dt_p up to the new
//         flow time, sampling the fields interpolated between the two levels
//         (their time lags the flow's by less than dt_p);
//      d. feed-back(flow), with two-way coupling only: the fluid gets the
//         opposite of the grains' fluid impulses, and is projected again.
// The flow may carry several grain groups ([[particles.group]]): one-way, they
// do not change the flow, so one LES serves all (each with its own d/h, seed,
// forces and outputs); they share the two captured levels, and do not collide
// with each other. Two-way, every group feeds back (projection is linear, so
// projecting after each group's source is projecting their sum once).
#include <memory>
#include <optional>

#include "coupling/les_sampler.hpp"
#include "coupling/momentum_source.hpp"
#include "flow/channel_flow.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace salto {

// The coupling's own keys (particles.release_time, .interpolation, .two_way).
struct CouplingParams {
  double release_time = 0.0;     // h/u_tau
  bool cubic = false;            // cubic Lagrange velocity interpolation, else trilinear
  bool single_precision = false; // read a float copy of the levels (trilinear only)
  bool two_way = false;
};
CouplingParams coupling_params_from_case(const CaseFile& scene);

// The particle setup of a scene whose grains live in the channel of `grid`:
// footprint and slab bounds from the flow, in grain diameters.
ParticleRunSetup particle_setup_in_channel(const ParticleRunSetup& scene_setup,
                                           const ChannelGrid& grid, double re_tau);

// One grain group as a scene declares it.
struct GrainGroupSpec {
  std::string name; // "" for a scene's own grains (outputs in the run's folder)
  ParticleRunSetup setup;
  RecorderParams recording;
  CouplingParams coupling;
};
GrainGroupSpec grain_group_from_case(const std::string& name, const CaseFile& scene);

// One group in the flow: its grains, their view of the flow, their records.
class GrainGroup {
public:
  GrainGroup(const GrainGroupSpec& spec, const ChannelGrid& grid, double re_tau, MPI_Comm comm);
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] bool released() const { return system_ != nullptr; }
  [[nodiscard]] double release_time() const { return coupling_.release_time; }
  [[nodiscard]] const SampleNeeds& needs() const { return needs_; }
  [[nodiscard]] const CouplingParams& coupling() const { return coupling_; }
  // Seeds the grains in the flow at `time` (h/u_tau); they sample `levels`
  // (not owned) from then on.
  void release(const FlowLevels* levels, double time, double crest_height);
  // The group's state under `at` in a checkpoint: whether it is released,
  // its clock, grains and records (ParticleSystem::write_state). read_state
  // makes a released group sample `levels` without seeding it. Collective.
  void write_state(H5File& file, const std::string& at);
  void read_state(H5File& file, const std::string& at, const FlowLevels* levels,
                  double crest_height);
  // Particle steps up to the channel time `flow_time` (never past end_time
  // in d/u*, when given); returns false once the group's end is reached.
  bool advance_to(double flow_time, double end_time = 1e300, long long max_steps = -1);
  void feed_back(ChannelFlow& flow); // two-way only
  [[nodiscard]] SnapshotSampler& sampler() { return *sampler_; }
  [[nodiscard]] const SnapshotSampler& sampler() const { return *sampler_; }

  [[nodiscard]] const Vec3& momentum_to_fluid() const { return to_fluid_; }
  [[nodiscard]] double step_seconds() const { return step_s_; }
  [[nodiscard]] long long particle_steps() const { return particle_steps_; }
  [[nodiscard]] const ParticleSystem* system() const { return system_.get(); }
  [[nodiscard]] ParticleSystem* system() { return system_.get(); }
  ParticleRecorder& recorder() { return recorder_; }
  [[nodiscard]] const ParticleRunSetup& setup() const { return setup_; }
  [[nodiscard]] double d_over_h() const { return d_over_h_; }
  [[nodiscard]] bool two_way() const { return coupling_.two_way; }

private:
  // The sampler, the grains (none yet) and the two-way source of a released group.
  void make_system(const FlowLevels* levels, double time, double crest_height);
  std::string name_;
  const ChannelGrid& grid_;
  MPI_Comm comm_;
  CouplingParams coupling_;
  ParticleRunSetup setup_;
  double d_over_h_;
  SampleNeeds needs_;
  std::unique_ptr<SnapshotSampler> sampler_; // the system holds a reference to it
  std::unique_ptr<ParticleSystem> system_;
  ParticleRecorder recorder_;
  double step_s_ = 0.0;
  long long particle_steps_ = 0;
  std::optional<MomentumSource> source_;
  Vec3 to_fluid_ = Vec3::Zero();
};

// The groups, built in place (they hold references into themselves: the
// vector must not grow afterwards).
std::vector<GrainGroup> make_grain_groups(const std::vector<GrainGroupSpec>& specs,
                                          const ChannelGrid& grid, double re_tau, MPI_Comm comm);

// What the forces of all groups read: each level is computed once for all.
SampleNeeds combined_needs(const std::vector<GrainGroup>& groups);
// Whether a group reads the levels' single-precision copy.
bool any_single_precision(const std::vector<GrainGroup>& groups);

class GrainsInFlow {
public:
  GrainsInFlow(const std::vector<GrainGroupSpec>& groups, const ChannelGrid& grid, double re_tau,
               MPI_Comm comm);
  // The scene's own grains as one group (tests).
  GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau, MPI_Comm comm);
  // Steps 2a-2d above, after each flow step. Collective.
  void step(ChannelFlow& flow);
  // Every group's state under "grains/" in a checkpoint written after step(),
  // and back: a restored run holds the restart's flow as its level and goes
  // on with step() after the next flow step. Collective.
  void write_state(H5File& file);
  void read_state(H5File& file, const ChannelFlow& flow);

  [[nodiscard]] std::vector<GrainGroup>& groups() { return groups_; }
  [[nodiscard]] const std::vector<GrainGroup>& groups() const { return groups_; }
  // The first group (the only one of a scene without [[particles.group]]).
  [[nodiscard]] const Vec3& momentum_to_fluid() const {
    return groups_.front().momentum_to_fluid();
  }
  [[nodiscard]] bool released() const { return groups_.front().released(); }
  [[nodiscard]] const ParticleSystem* system() const { return groups_.front().system(); }
  [[nodiscard]] const ParticleRunSetup& setup() const { return groups_.front().setup(); }
  [[nodiscard]] double d_over_h() const { return groups_.front().d_over_h(); }

private:
  const ChannelGrid& grid_;
  MPI_Comm comm_;
  std::vector<GrainGroup> groups_;
  SampleNeeds needs_;
  // The channel height (h) below which the grains of every group sample the
  // next flow step.
  [[nodiscard]] double sampled_top() const;
  FlowLevels levels_;
  bool capturing_ = false; // a level is held (some group released)
  // Two-way, the flow as captured this step, before the grains fed back: the
  // level a continued run must hold (the checkpoint's flow is fed back).
  std::optional<FlowState> captured_;
  [[nodiscard]] bool two_way() const;
};

} // namespace salto
