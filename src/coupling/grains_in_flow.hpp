#pragma once
// Grains in the live LES, in one process. One coupled step:
//   1. the LES advances one step dt_f (flow/channel_flow.cpp: RK3 with a
//      projection per substep);
//   2. grains_in_flow.step(flow):
//      a. release-if-due: once the flow passes particles.release_time the
//         grains are seeded (and nothing else happens this step);
//      b. the new velocity is captured as the later of two time levels;
//      c. advance-to(t): the grains take their own steps dt_p up to the new
//         flow time, sampling the fields interpolated between the two levels
//         (their time lags the flow's by less than dt_p);
//      d. feed-back(flow), with two-way coupling only: the fluid gets the
//         opposite of the grains' fluid impulses, and is projected again.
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
  double release_time = 0.0; // h/u_tau
  bool cubic = false;        // cubic Lagrange velocity interpolation, else trilinear
  bool two_way = false;
};
CouplingParams coupling_params_from_case(const CaseFile& scene);

// The particle setup of a scene whose grains live in the channel of `grid`:
// footprint and slab bounds from the flow, in grain diameters.
ParticleRunSetup particle_setup_in_channel(const ParticleRunSetup& scene_setup,
                                           const ChannelGrid& grid, double re_tau);

class GrainsInFlow {
public:
  GrainsInFlow(const ParticleRunSetup& scene_setup, const RecorderParams& recording,
               const CouplingParams& coupling, const ChannelGrid& grid, double re_tau,
               MPI_Comm comm);
  // All from the scene's keys.
  GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau, MPI_Comm comm);
  // Steps 2a-2d above, after each flow step. Collective.
  void step(ChannelFlow& flow);

  // Momentum given to the fluid so far (two-way coupling), channel units.
  [[nodiscard]] const Vec3& momentum_to_fluid() const { return to_fluid_; }
  [[nodiscard]] bool released() const { return system_ != nullptr; }
  [[nodiscard]] double step_seconds() const { return step_s_; }
  [[nodiscard]] long long particle_steps() const { return particle_steps_; }
  [[nodiscard]] const ParticleSystem* system() const { return system_.get(); }
  ParticleRecorder& recorder() { return recorder_; }
  [[nodiscard]] const ParticleRunSetup& setup() const { return setup_; }
  [[nodiscard]] double d_over_h() const { return d_over_h_; }

private:
  void release(ChannelFlow& flow);
  void capture_level(const FlowState& state);
  void advance_to(double flow_time);
  void feed_back(ChannelFlow& flow);

  const ChannelGrid& grid_;
  MPI_Comm comm_;
  CouplingParams coupling_;
  ParticleRunSetup setup_;
  double d_over_h_;
  SampleNeeds needs_;
  FlowSnapshot earlier_, later_;
  std::optional<SnapshotSampler> sampler_;
  std::unique_ptr<ParticleSystem> system_;
  ParticleRecorder recorder_;
  double step_s_ = 0.0;
  long long particle_steps_ = 0;
  std::optional<MomentumSource> source_;
  Vec3 to_fluid_ = Vec3::Zero();
};

} // namespace salto
