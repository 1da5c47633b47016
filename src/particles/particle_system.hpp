#pragma once
// The Lagrangian saltation model's step over all grains of a rank: each
// grain's free flight (grain_flight.hpp) up to its impacts with the random
// rough bed (rough_bed.hpp), resting and relaunch, then grain-grain
// collisions (grain_collisions.cpp), then migration between ranks
// (grain_exchange.hpp); jumps are recorded as they end.
#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "core/phase_timers.hpp"
#include "particles/basset_history.hpp"
#include "particles/cell_list.hpp"
#include "particles/counter_rng.hpp"
#include "particles/flow_sampler.hpp"
#include "particles/grain_audit.hpp"
#include "particles/grain_exchange.hpp"
#include "particles/grain_flight.hpp"
#include "particles/jump_statistics.hpp"
#include "particles/particle_params.hpp"
#include "particles/particle_store.hpp"

namespace salto {

class H5File;

struct ParticleRunSetup {
  ParticleParams params;
  double dt = 0.02;              // d/u*
  double lx = 255.0, lz = 127.5; // periodic footprint of the bed (d)
  bool collisions = false;       // particle-particle
  BassetMethod basset_method = BassetMethod::WindowTail;
  double rest_time = 0.0;              // d/u* a resting grain waits before relaunch
  Vec3 launch_velocity{4.5, 1.5, 0.0}; // u*, at start and at relaunch
  std::uint64_t seed = 1;
  // z-bounds of the ranks' slabs (size nranks + 1, in d) when they must match
  // a flow decomposition; empty: equal slabs.
  std::vector<double> slab_bounds;
  // The grains of the scene: how many, where they start, how long they run.
  long long count = 0;
  double seed_height = 1.0, seed_floor = 0.5; // d above the crests
  double end_time = 1000.0;                   // d/u*, runs without the LES
  double top = 1e300; // d above the crests: the highest a grain centre may be (a channel's top)
  double bed_virtual_origin = 0.25; // d below the crests, for the log law
  BedRoughness bed_roughness;
  // Integrity checks (grain_audit.hpp) at the end of every N-th step, with the
  // energy balance of that step's collisions; 0: none, at no cost.
  long long audit_interval = 0;
};

class ParticleSystem {
public:
  ParticleSystem(const ParticleRunSetup& setup, const FlowSampler& flow, MPI_Comm comm);

  // Places `count` grains over the footprint (ids 0..count-1), just above the bed.
  void seed_particles(long long count, double max_height, double min_height = 0.5);
  // The scene's grains (setup count, seed_height, seed_floor).
  void seed_particles() { seed_particles(setup_.count, setup_.seed_height, setup_.seed_floor); }
  // Adds one particle (on the rank that owns its z); for tests.
  void add_particle(std::uint64_t id, const Vec3& x, const Vec3& u,
                    const Vec3& spin = Vec3::Zero());

  void step(); // one particle step of dt
  // Two-way coupling: called for every grain after its free flight in a step
  // with its position and the impulse the fluid gave it (per unit grain volume,
  // units rho u*: s du minus the submerged weight's share; bed and grain
  // contacts excluded). Unset: nothing is computed.
  using ImpulseSink = std::function<void(const Vec3& position, const Vec3& impulse)>;
  void set_impulse_sink(ImpulseSink sink) { impulse_sink_ = std::move(sink); }
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] long long steps() const { return step_; }
  [[nodiscard]] const ParticleStore& store() const { return store_; }
  ParticleStore& store() { return store_; }
  [[nodiscard]] const BassetHistory& basset_history() const { return basset_; }
  [[nodiscard]] const std::vector<Jump>& local_jumps() const { return jumps_; }
  [[nodiscard]] long long global_count() const;
  PhaseTimers& timers() { return timers_; }
  [[nodiscard]] const PhaseTimers& timers() const { return timers_; }
  [[nodiscard]] const ParticleRunSetup& setup() const { return setup_; }
  [[nodiscard]] const FlowSampler& flow() const { return flow_; }

  // Counters summed over ranks.
  struct Counters {
    long long bed_impacts = 0, particle_collisions = 0, rest_events = 0, double_collisions = 0;
    // Hops begun at a bed rebound and driven back into the bed by a grain
    // collision in the same step: unresolved by the step, not counted as jumps.
    long long sub_step_hops = 0;
  };
  [[nodiscard]] Counters counters() const;
  // The integrity checks' worst values so far (setup audit_interval); the same
  // on every rank.
  [[nodiscard]] const GrainAudit& audit() const { return audit_; }
  // All jumps, gathered on the root rank (empty elsewhere).
  [[nodiscard]] std::vector<Jump> gather_jumps() const;
  // Full state rows (id, x, y, z, u, v, w, ox, oy, oz) of the grains with
  // id < below, gathered on the root and ordered by id.
  [[nodiscard]] std::vector<std::array<double, 10>> gather_states(std::uint64_t below) const;
  // The forces on the grains with id < below at the current state, per unit
  // grain volume (rho u*^2/d): id, then weight, drag, lift, Magnus, fluid
  // inertia (fluid acceleration + added mass) and Basset, 3 components each
  // (zero for forces the scene leaves out). Gathered on the root, by id.
  [[nodiscard]] std::vector<std::array<double, 19>> gather_forces(std::uint64_t below) const;
  // The fluid's streamwise velocity (u*) at `height` above the crests (d),
  // averaged over a 16 x 8 lattice of the footprint at the current time. Collective.
  [[nodiscard]] double mean_fluid_u(double height) const;
  // Unwrapped positions of every particle, gathered on the root.
  void gather_positions(std::vector<std::uint64_t>& ids, std::vector<double>& x,
                        std::vector<double>& z) const;

private:
  // first_flight: the step's whole flight from its start (advance_lanes), or
  // null for a grain at rest when the step began.
  void advance_particle(std::size_t p, const GrainFlight::Result* first_flight);
  // The grains' flights in blocks of GrainFlight::kLanes, each block's grains
  // then advanced in index order.
  void advance_all();
  // The Basset force over the step of grain p from the history's mean `mean`.
  [[nodiscard]] BassetForce basset_force(std::size_t p, const Vec3& mean) const;
  // A resting grain whose rest is over, or that was struck, starts a jump with
  // its launch (or struck) velocity u and spin; false while it still rests.
  bool wakes(std::size_t p, const Vec3& x, Vec3& u, Vec3& spin);
  // A rebound from the bed at t_impact, with rest_of_step (d/u*) of the
  // step still to fly after it (0 at a step's end): the history restarts there.
  void bed_impact(std::size_t p, Vec3& x, Vec3& u, Vec3& spin, double t_impact,
                  double rest_of_step);
  void record_jump_end(std::size_t p, double t_impact);
  void come_to_rest(std::size_t p, Vec3& x, Vec3& u, Vec3& spin);
  void stop_on_nonfinite_grains() const; // throws NumericalError (collective)
  // Orders this rank's grains by where they are (z, then x, in 2 d cells), so
  // grains that sample the same flow cells follow each other through memory.
  // Every decision is ordered by grain ids, so the order changes no result.
  void sort_by_place();
  static constexpr long long kSortInterval = 25; // steps
  // The parts with their own files reach the grains' state.
  friend class GrainCollisions; // grain_collisions.cpp
  friend class GrainCheckpoint; // grain_checkpoint.cpp

  ParticleRunSetup setup_;
  const FlowSampler& flow_;
  MPI_Comm comm_;
  int rank_ = 0, nranks_ = 1;
  SampleNeeds needs_; // what the scene's forces read from the flow
  GrainFlight flight_;
  GrainExchange exchange_;
  ParticleStore store_;
  BassetHistory basset_;
  std::vector<Vec3> history_means_; // each grain's BassetHistory::step_mean at the step's start
  CounterRng rng_;
  ImpulseSink impulse_sink_;
  double basset_coefficient_;
  double time_ = 0.0;
  long long step_ = 0;
  std::vector<Jump> jumps_;
  Counters counters_;
  GrainAudit audit_;
  PhaseTimers timers_;
};

} // namespace salto
