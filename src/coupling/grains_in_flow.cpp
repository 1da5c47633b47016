#include "coupling/grains_in_flow.hpp"

#include <chrono>
#include <utility>

#include "core/phase_timers.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

ParticleRunSetup particle_setup_in_channel(const CaseFile& scene, const ChannelGrid& grid,
                                           double re_tau) {
  ParticleRunSetup s = particle_setup_from_case(scene);
  const double d_over_h = s.params.re_star() / re_tau;
  s.lx = grid.lx / d_over_h;
  s.lz = grid.lz / d_over_h;
  s.slab_bounds.clear();
  for (int r = 0; r < grid.nranks; ++r)
    s.slab_bounds.push_back(grid.slab_starts[r] * grid.dz / d_over_h);
  s.slab_bounds.push_back(s.lz);
  return s;
}

GrainsInFlow::GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau,
                           MPI_Comm comm)
    : scene_(scene), grid_(grid), comm_(comm),
      setup_(particle_setup_in_channel(scene, grid, re_tau)),
      d_over_h_(setup_.params.re_star() / re_tau), earlier_(grid), later_(grid),
      recorder_(scene, setup_, comm, setup_.params.re_star() / re_tau),
      needs_(sample_needs(setup_.params)) {}

void GrainsInFlow::after_flow_step(ChannelFlow& flow) {
  const FlowState& state = flow.state();
  if (!system_) {
    if (state.time < scene_.real("particles.release_time")) return;
    later_.capture(state, grid_, needs_, comm_);
    earlier_ = later_;
    sampler_.emplace(grid_, d_over_h_, state.time,
                     scene_.text("particles.interpolation") == "cubic");
    sampler_->set_levels(&earlier_, &later_);
    system_ = std::make_unique<ParticleSystem>(setup_, *sampler_, comm_);
    system_->seed_particles(scene_.integer("particles.count"), scene_.real("particles.seed_height"),
                            scene_.real("particles.seed_floor"));
    if (scene_.boolean("particles.two_way")) {
      source_.emplace(grid_, d_over_h_, comm_);
      system_->set_impulse_sink(
          [this](const Vec3& x, const Vec3& impulse) { source_->deposit(x, impulse); });
    }
    return;
  }
  std::swap(earlier_, later_);
  later_.capture(state, grid_, needs_, comm_);
  sampler_->set_levels(&earlier_, &later_);
  const double target = sampler_->to_particle_time(later_.time);
  const auto t0 = std::chrono::steady_clock::now();
  const long long n = system_->global_count();
  while (system_->time() + setup_.dt <= target + 1e-9 * setup_.dt) {
    system_->step();
    particle_steps_ += n;
    recorder_.after_step(*system_);
  }
  step_s_ += seconds_since(t0);
  if (source_) to_fluid_ += source_->apply(flow);
}

} // namespace salto
