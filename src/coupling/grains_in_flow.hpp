#pragma once
// Grains in the live LES, in one process: after every flow step the new
// velocity is captured, and the particles advance with their own step dt_p up
// to the new flow time, sampling the fields interpolated between the flow's
// last two time levels. Their time lags the flow's by less than dt_p.
#include <memory>
#include <optional>

#include "coupling/les_sampler.hpp"
#include "coupling/momentum_source.hpp"
#include "flow/channel_flow.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace salto {

// The particle setup of a scene whose grains live in the channel of `grid`:
// footprint and slab bounds from the flow, in grain diameters.
ParticleRunSetup particle_setup_in_channel(const CaseFile& scene, const ChannelGrid& grid,
                                           double re_tau);

class GrainsInFlow {
public:
  GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau, MPI_Comm comm);
  // Releases the grains once the flow passes particles.release_time, then
  // advances them to the flow's time. Collective.
  // With two-way coupling on, the grains' impulses are then given back to `flow`.
  void after_flow_step(ChannelFlow& flow);
  // Momentum given to the fluid so far (two-way coupling), channel units.
  [[nodiscard]] const Vec3& momentum_to_fluid() const { return to_fluid_; }
  [[nodiscard]] bool released() const { return system_ != nullptr; }
  [[nodiscard]] double step_seconds() const { return step_s_; }
  [[nodiscard]] long long particle_steps() const { return particle_steps_; }
  [[nodiscard]] const ParticleSystem* system() const { return system_.get(); }
  ParticleRecorder& recorder() { return recorder_; }
  [[nodiscard]] const ParticleRunSetup& setup() const { return setup_; }

private:
  const CaseFile& scene_;
  const ChannelGrid& grid_;
  MPI_Comm comm_;
  ParticleRunSetup setup_;
  double d_over_h_;
  FlowSnapshot earlier_, later_;
  std::optional<SnapshotSampler> sampler_;
  std::unique_ptr<ParticleSystem> system_;
  ParticleRecorder recorder_;
  double step_s_ = 0.0;
  long long particle_steps_ = 0;
  SampleNeeds needs_;
  std::optional<MomentumSource> source_;
  Vec3 to_fluid_ = Vec3::Zero();
};

} // namespace salto
