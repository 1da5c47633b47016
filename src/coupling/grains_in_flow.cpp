#include "coupling/grains_in_flow.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/mpi_comm.hpp"
#include "core/phase_timers.hpp"
#include "core/run_clock.hpp"
#include "particles/grain_checkpoint.hpp"
#include "particles/particle_setup.hpp"

namespace salto {

CouplingParams coupling_params_from_case(const CaseFile& scene) {
  CouplingParams c;
  c.release_time = scene.real("particles.release_time");
  c.cubic = scene.text("particles.interpolation") == "cubic";
  // The cubic stencil reads the double-precision levels (the key is then inert).
  c.single_precision = scene.text("particles.sample_precision") == "single" && !c.cubic;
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
  s.top = (grid.y_face.back() - grid.y_face.front()) / d_over_h - 0.5;
  return s;
}

GrainGroupSpec grain_group_from_case(const std::string& name, const CaseFile& scene) {
  return {name, particle_setup_from_case(scene), recorder_params_from_case(scene),
          coupling_params_from_case(scene)};
}

GrainGroup::GrainGroup(const GrainGroupSpec& spec, const ChannelGrid& grid, double re_tau,
                       MPI_Comm comm)
    : name_(spec.name), grid_(grid), comm_(comm), coupling_(spec.coupling),
      setup_(particle_setup_in_channel(spec.setup, grid, re_tau)),
      d_over_h_(setup_.params.re_star() / re_tau), needs_(sample_needs(setup_.params)),
      recorder_(spec.recording, setup_, comm, d_over_h_) {}

void GrainGroup::release(const FlowLevels* levels, double time, double crest_height) {
  make_system(levels, time, crest_height);
  system_->seed_particles();
}

void GrainGroup::make_system(const FlowLevels* levels, double time, double crest_height) {
  sampler_ = std::make_unique<SnapshotSampler>(grid_, d_over_h_, time, coupling_.cubic,
                                               crest_height, coupling_.single_precision);
  sampler_->set_levels(levels);
  system_ = std::make_unique<ParticleSystem>(setup_, *sampler_, comm_);
  if (coupling_.two_way) {
    source_.emplace(grid_, d_over_h_, comm_, crest_height);
    system_->set_impulse_sink(
        [this](const Vec3& x, const Vec3& impulse) { source_->deposit(x, impulse); });
  }
}

bool GrainGroup::advance_to(double flow_time, double end_time, long long max_steps) {
  const double target = std::min(sampler_->to_particle_time(flow_time), end_time);
  const auto t0 = std::chrono::steady_clock::now();
  const long long n = system_->global_count();
  while (RunClock::fits_before(system_->time(), setup_.dt, target) &&
         (max_steps < 0 || system_->steps() < max_steps)) {
    system_->step();
    particle_steps_ += n;
    recorder_.after_step(*system_);
  }
  step_s_ += seconds_since(t0);
  return RunClock::fits_before(system_->time(), setup_.dt, end_time) &&
         (max_steps < 0 || system_->steps() < max_steps);
}

void GrainGroup::write_state(H5File& file, const std::string& at) {
  file.write_array(at + "/group",
                   {released() ? 1.0 : 0.0, released() ? sampler_->time_origin() : 0.0, step_s_,
                    static_cast<double>(particle_steps_), to_fluid_.x(), to_fluid_.y(),
                    to_fluid_.z()});
  if (released()) GrainCheckpoint::write(*system_, file, at + "/system");
  recorder_.write_state(file, at + "/record");
}

void GrainGroup::read_state(H5File& file, const std::string& at, const FlowLevels* levels,
                            double crest_height) {
  const std::vector<double> g = file.read_array(at + "/group");
  if (g.size() != 7) throw InputError("checkpoint: '" + at + "/group' is not a group's record");
  if (g[0] != 0.0) {
    make_system(levels, g[1], crest_height);
    GrainCheckpoint::read(*system_, file, at + "/system");
  }
  step_s_ = g[2];
  particle_steps_ = static_cast<long long>(g[3]);
  to_fluid_ = Vec3(g[4], g[5], g[6]);
  recorder_.read_state(file, at + "/record");
}

void GrainGroup::feed_back(ChannelFlow& flow) {
  if (source_) to_fluid_ += source_->apply(flow);
}

SampleNeeds combined_needs(const std::vector<GrainGroup>& groups) {
  SampleNeeds all{false, false, false};
  for (const auto& g : groups) {
    all.top_bottom = all.top_bottom || g.needs().top_bottom;
    all.vorticity = all.vorticity || g.needs().vorticity;
    all.dudt = all.dudt || g.needs().dudt;
  }
  return all;
}

bool any_single_precision(const std::vector<GrainGroup>& groups) {
  return std::any_of(groups.begin(), groups.end(),
                     [](const GrainGroup& g) { return g.coupling().single_precision; });
}

std::vector<GrainGroup> make_grain_groups(const std::vector<GrainGroupSpec>& specs,
                                          const ChannelGrid& grid, double re_tau, MPI_Comm comm) {
  std::vector<GrainGroup> groups;
  groups.reserve(specs.size()); // groups hold references into themselves: never moved later
  for (const auto& spec : specs)
    groups.emplace_back(spec, grid, re_tau, comm);
  return groups;
}

GrainsInFlow::GrainsInFlow(const std::vector<GrainGroupSpec>& groups, const ChannelGrid& grid,
                           double re_tau, MPI_Comm comm)
    : grid_(grid), comm_(comm), groups_(make_grain_groups(groups, grid, re_tau, comm)),
      needs_(combined_needs(groups_)), levels_(grid, needs_, any_single_precision(groups_)) {}

GrainsInFlow::GrainsInFlow(const CaseFile& scene, const ChannelGrid& grid, double re_tau,
                           MPI_Comm comm)
    : GrainsInFlow(std::vector<GrainGroupSpec>{grain_group_from_case("", scene)}, grid, re_tau,
                   comm) {}

void GrainsInFlow::write_state(H5File& file) {
  file.write_array("grains/capturing", {capturing_ ? 1.0 : 0.0});
  if (captured_) {
    file.write_field("grains/level/u", captured_->u, grid_.ny, grid_);
    file.write_field("grains/level/v", captured_->v, grid_.ny + 1, grid_);
    file.write_field("grains/level/w", captured_->w, grid_.ny, grid_);
    file.write_scalar("grains/level/time", captured_->time);
  }
  for (std::size_t i = 0; i < groups_.size(); ++i)
    groups_[i].write_state(file, "grains/" + std::to_string(i));
}

void GrainsInFlow::read_state(H5File& file, const ChannelFlow& flow) {
  const double crest = flow.params().roughness.height;
  for (std::size_t i = 0; i < groups_.size(); ++i)
    groups_[i].read_state(file, "grains/" + std::to_string(i), &levels_, crest);
  // The checkpoint was written after the grains had reached this flow state,
  // which was then the later level: it becomes the earlier one at the next step.
  capturing_ = file.read_scalar("grains/capturing") != 0.0;
  if (!capturing_) return;
  if (!file.has("grains/level/u")) { // one-way: the level is the checkpoint's flow
    levels_.hold(flow.state(), comm_);
    return;
  }
  captured_.emplace(grid_);
  file.read_field("grains/level/u", captured_->u, grid_.ny, grid_);
  file.read_field("grains/level/v", captured_->v, grid_.ny + 1, grid_);
  file.read_field("grains/level/w", captured_->w, grid_.ny, grid_);
  captured_->time = file.read_scalar("grains/level/time");
  apply_boundary_conditions(*captured_, flow.params().bottom, flow.params().top, comm_);
  levels_.hold(*captured_, comm_);
}

double GrainsInFlow::sampled_top() const {
  // A grain's top, plus a margin far beyond what it travels in a flow step
  // (0.1 d to 1 d at the thesis's steps), for the levels' two time slots.
  constexpr double kMarginInDiameters = 8.0;
  double top = 0.0;
  for (const auto& g : groups_) {
    if (!g.released()) continue;
    const std::vector<double>& y = g.system()->store().y;
    const double highest = y.empty() ? 0.0 : *std::max_element(y.begin(), y.end());
    top = std::max(top,
                   g.sampler().to_channel(Vec3(0.0, highest + 0.5 + kMarginInDiameters, 0.0)).y());
  }
  return Comm(comm_).max(top);
}

bool GrainsInFlow::two_way() const {
  return std::any_of(groups_.begin(), groups_.end(),
                     [](const GrainGroup& g) { return g.two_way(); });
}

void GrainsInFlow::step(ChannelFlow& flow) {
  const FlowState& state = flow.state();
  if (capturing_) levels_.push(state, comm_, sampled_top());
  if (two_way()) {
    if (!captured_) captured_.emplace(grid_);
    captured_->u = state.u, captured_->v = state.v, captured_->w = state.w;
    captured_->time = state.time;
  }
  for (auto& g : groups_) {
    if (g.released()) {
      g.advance_to(levels_.later_time());
      g.feed_back(flow);
    } else if (state.time >= g.release_time()) {
      if (!capturing_) {
        levels_.hold(state, comm_);
        capturing_ = true;
      }
      // Seeded at this level; they step from the next flow step on.
      g.release(&levels_, state.time, flow.params().roughness.height);
    }
  }
}

} // namespace salto
