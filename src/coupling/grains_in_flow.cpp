#include "coupling/grains_in_flow.hpp"

#include <chrono>
#include <utility>

#include "core/phase_timers.hpp"
#include "core/run_clock.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

CouplingParams coupling_params_from_case(const CaseFile& scene) {
  CouplingParams c;
  c.release_time = scene.real("particles.release_time");
  c.cubic = scene.text("particles.interpolation") == "cubic";
  c.two_way = scene.boolean("particles.two_way");
  return c;
}

ParticleRunSetup particle_setup_in_channel(const ParticleRunSetup& scene_setup,
                                           const ChannelGrid& grid, double re_tau) {
  ParticleRunSetup s = scene_setup;
  const double d_over_h = s.params.re_star() / re_tau;
  s.lx = grid.lx / d_over_h;
  s.lz = grid.lz / d_over_h;
  s.slab_bounds.clear();
  for (int r = 0; r < grid.nranks; ++r)
    s.slab_bounds.push_back(grid.slab_starts[r] * grid.dz / d_over_h);
  s.slab_bounds.push_back(s.lz);
  return s;
}

GrainsInFlow::GrainsInFlow(const ParticleRunSetup& scene_setup, const RecorderParams& recording,
                           const CouplingParams& coupling, const ChannelGrid& grid, double re_tau,
                           MPI_Comm comm)
    : grid_(grid), comm_(comm), coupling_(coupling),
      setup_(particle_setup_in_channel(scene_setup, grid, re_tau)),
      d_over_h_(setup_.params.re_star() / re_tau), needs_(sample_needs(setup_.params)),
      earlier_(grid), later_(grid), recorder_(recording, setup_, comm, d_over_h_) {}

GrainsInFlow::GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau,
                           MPI_Comm comm)
    : GrainsInFlow(particle_setup_from_case(scene), recorder_params_from_case(scene),
                   coupling_params_from_case(scene), grid, re_tau, comm) {}

void GrainsInFlow::step(ChannelFlow& flow) {
  if (!released()) {
    if (flow.state().time >= coupling_.release_time) release(flow);
    return;
  }
  capture_level(flow.state());
  advance_to(later_.time);
  if (source_) feed_back(flow);
}

void GrainsInFlow::release(ChannelFlow& flow) {
  const FlowState& state = flow.state();
  later_.capture(state, grid_, needs_, comm_);
  earlier_ = later_;
  const double crest = flow.params().roughness.height;
  sampler_.emplace(grid_, d_over_h_, state.time, coupling_.cubic, crest);
  sampler_->set_levels(&earlier_, &later_);
  system_ = std::make_unique<ParticleSystem>(setup_, *sampler_, comm_);
  system_->seed_particles();
  if (coupling_.two_way) {
    source_.emplace(grid_, d_over_h_, comm_, crest);
    system_->set_impulse_sink(
        [this](const Vec3& x, const Vec3& impulse) { source_->deposit(x, impulse); });
  }
}

void GrainsInFlow::capture_level(const FlowState& state) {
  std::swap(earlier_, later_);
  later_.capture(state, grid_, needs_, comm_);
  sampler_->set_levels(&earlier_, &later_);
}

void GrainsInFlow::advance_to(double flow_time) {
  const double target = sampler_->to_particle_time(flow_time);
  const auto t0 = std::chrono::steady_clock::now();
  const long long n = system_->global_count();
  while (RunClock::fits_before(system_->time(), setup_.dt, target)) {
    system_->step();
    particle_steps_ += n;
    recorder_.after_step(*system_);
  }
  step_s_ += seconds_since(t0);
}

void GrainsInFlow::feed_back(ChannelFlow& flow) {
  to_fluid_ += source_->apply(flow);
}

} // namespace salto
