#include "particles/particle_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "particles/drag.hpp"
#include "particles/grain_collisions.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/rough_bed.hpp"

namespace salto {

namespace {
// What is left of a step below this (d/u*) is its end.
constexpr double kEndOfStep = 1e-14;
} // namespace

ParticleSystem::ParticleSystem(const ParticleRunSetup& setup, const FlowSampler& flow,
                               MPI_Comm comm)
    : setup_(setup), flow_(flow), comm_(comm), needs_(sample_needs(setup.params)),
      flight_(setup_.params, flow, needs_), exchange_(setup.lz, setup.slab_bounds, comm),
      basset_(setup.basset_method, setup.params.basset_window, setup.dt,
              setup.params.basset_initial_slip),
      rng_(setup.seed), basset_coefficient_(9.0 / std::sqrt(M_PI * setup.params.re_star())) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &nranks_);
}

void ParticleSystem::add_particle(std::uint64_t id, const Vec3& x, const Vec3& u,
                                  const Vec3& spin) {
  if (!exchange_.owns(x.z())) return;
  const std::size_t p = store_.size();
  store_.resize(p + 1);
  basset_.resize(p + 1);
  store_.id[p] = id;
  store_.set_position(p, x);
  store_.set_velocity(p, u);
  store_.set_spin(p, spin);
  store_.jump_t0[p] = time_;
  store_.jump_x0[p] = x.x();
  store_.jump_max_y[p] = x.y();
  basset_.reset(p, setup_.params.history_variable(flow_.sample(x, time_, kVelocityOnly).u, u));
}

void ParticleSystem::seed_particles(long long count, double max_height, double min_height) {
  for (long long n = 0; n < count; ++n) {
    const auto id = static_cast<std::uint64_t>(n);
    const auto r = rng_.uniform4(id, 0, 0xFFFFFFFFu);
    const double floor = std::max(min_height, kContactLevel) + 1e-9;
    const Vec3 x(r[0] * setup_.lx, floor + r[1] * std::max(max_height - floor, 0.0),
                 r[2] * setup_.lz);
    add_particle(id, x, setup_.launch_velocity);
  }
}

long long ParticleSystem::global_count() const {
  return Comm(comm_).sum(static_cast<long long>(store_.size()));
}

void ParticleSystem::record_jump_end(std::size_t p, double t_impact) {
  const double duration = t_impact - store_.jump_t0[p];
  if (store_.jump_steps[p] > 0 && duration > 0.0) {
    Jump j{store_.id[p],
           store_.jump_t0[p],
           store_.jump_max_y[p] - kContactLevel,
           store_.x[p] - store_.jump_x0[p],
           (store_.x[p] - store_.jump_x0[p]) / duration, // mean u = L / T, exact at any step
           duration,
           store_.jumps_done[p]};
    jumps_.push_back(j);
    ++store_.jumps_done[p];
  }
}

void ParticleSystem::come_to_rest(std::size_t p, Vec3& x, Vec3& u, Vec3& spin) {
  x.y() = kContactLevel;
  u.setZero();
  spin.setZero();
  store_.resting[p] = 1;
  store_.rest_until[p] = time_ + setup_.rest_time;
  ++store_.rest_events[p];
  ++counters_.rest_events;
}

void ParticleSystem::bed_impact(std::size_t p, Vec3& x, Vec3& u, Vec3& spin, double t_impact,
                                double rest_of_step) {
  ScopedTimer timer(timers_.slot("bed_collision"));
  const ParticleParams& P = setup_.params;
  store_.set_position(p, x);
  record_jump_end(p, t_impact);
  SphereState grain{u, spin};
  const auto rebound =
      P.bed_model == BedModel::TiltedPlane ? tilted_plane_rebound : rough_bed_rebound;
  const BedImpact impact =
      rebound(grain, P.impact_restitution(), P.friction, P.pocket_angle, rng_, store_.id[p],
              static_cast<std::uint64_t>(step_), static_cast<std::uint64_t>(store_.bed_impacts[p]));
  ++store_.bed_impacts[p];
  ++counters_.bed_impacts;
  if (impact.rebounds > 1) ++counters_.double_collisions;
  u = grain.velocity;
  spin = grain.spin;
  x.y() = kContactLevel;
  // A new jump starts here.
  store_.jump_t0[p] = t_impact;
  store_.jump_x0[p] = x.x();
  store_.jump_max_y[p] = kContactLevel;
  store_.jump_steps[p] = 0;
  if (u.y() < P.rest_speed) come_to_rest(p, x, u, spin);
  if (P.restarts_history_at_impacts())
    basset_.reset(p, P.history_variable(flow_.sample(x, t_impact, kVelocityOnly).u, u),
                  rest_of_step > kEndOfStep ? rest_of_step / setup_.dt : 1.0);
}

bool ParticleSystem::wakes(std::size_t p, const Vec3& x, Vec3& u, Vec3& spin) {
  // A resting grain moves again when its rest is over (launched from the
  // bed) or when another grain struck it (it flies off with that velocity).
  const bool struck = !u.isZero(0.0) || !spin.isZero(0.0);
  if (!struck && time_ + 1e-12 < store_.rest_until[p]) return false;
  store_.resting[p] = 0;
  if (!struck) {
    u = setup_.launch_velocity;
    spin.setZero();
  }
  store_.jump_t0[p] = time_;
  store_.jump_x0[p] = x.x();
  store_.jump_max_y[p] = x.y();
  store_.jump_steps[p] = 0;
  if (setup_.params.forces.has(Force::Basset))
    basset_.reset(p, setup_.params.history_variable(flow_.sample(x, time_, kVelocityOnly).u, u));
  return true;
}

BassetForce ParticleSystem::basset_force(std::size_t p, const Vec3& mean) const {
  if (!setup_.params.forces.has(Force::Basset)) return {};
  return {basset_coefficient_ * mean, basset_.last_slip(p),
          basset_coefficient_ * basset_.own_step_gain(p)};
}

void ParticleSystem::advance_particle(std::size_t p, const GrainFlight::Result* first_flight) {
  Vec3 x = store_.position(p), u = store_.velocity(p), spin = store_.spin(p);
  if (store_.resting[p] && !wakes(p, x, u, spin)) return;
  double t = time_, h_left = setup_.dt;
  Vec3 slip_end = Vec3::Zero();
  // Fluid impulse over the free-flight parts of the step (two-way coupling).
  Vec3 impulse = Vec3::Zero();
  const Vec3 weight =
      setup_.params.forces.has(Force::Weight) ? submerged_weight(setup_.params) : Vec3::Zero();
  const double s = setup_.params.s();
  const bool basset_restarts = setup_.params.restarts_history_at_impacts();
  bool slip_end_is_new = true; // flown since the history last restarted: slip_end is pushed
  for (int sub = 0; sub < 8 && h_left > kEndOfStep; ++sub) {
    // The history force's mean over the (rest of the) step; an impact
    // restarts the history, and what is left of the step is its first step.
    // The first part of a flying grain's step is the flight of its block.
    const bool basset = setup_.params.forces.has(Force::Basset);
    const GrainFlight::Result flight =
        sub == 0 && first_flight != nullptr
            ? *first_flight
            : flight_.advance({x, u, spin},
                              basset_force(p, basset ? basset_.step_mean(p) : Vec3::Zero()), h_left,
                              t);
    const GrainState& f = flight.end;
    slip_end = flight.slip_end;
    slip_end_is_new = true;
    if (f.x.y() >= kContactLevel) {
      if (impulse_sink_) impulse += s * (f.u - u) - weight * h_left;
      x = f.x, u = f.u, spin = f.spin;
      store_.jump_max_y[p] = std::max(store_.jump_max_y[p], x.y());
      t += h_left;
      h_left = 0.0;
      break;
    }
    // The centre comes down through the contact level inside the step: go
    // back to the crossing on the step's path.
    GrainState c;
    const double tau = GrainFlight::first_crossing({x, u, spin}, flight, h_left, kContactLevel, c);
    if (impulse_sink_) impulse += s * (c.u - u) - weight * tau;
    t += tau;
    h_left -= tau;
    x = c.x, u = c.u, spin = c.spin;
    ++store_.jump_steps[p];
    bed_impact(p, x, u, spin, t, h_left);
    // Restarted at the step's end, the history's first step is the next one.
    if (basset_restarts) slip_end_is_new = false;
    if (store_.resting[p]) break;
  }
  ++store_.jump_steps[p];
  store_.set_position(p, x);
  store_.set_velocity(p, u);
  store_.set_spin(p, spin);
  if (setup_.params.forces.has(Force::Basset) && !store_.resting[p]) {
    if (slip_end_is_new)
      basset_.push(p, slip_end);
    else // restarted with nothing flown after it: the next step is its first
      basset_.make_first_step_whole(p);
  }
  if (impulse_sink_) impulse_sink_(x, impulse);
}

void ParticleSystem::advance_all() {
  const std::size_t n = store_.size();
  // The history part of every grain's Basset force over the step, in one
  // pass: a grain's window sum is one chain of dependent additions, taken
  // for several grains side by side.
  const bool basset = setup_.params.forces.has(Force::Basset);
  if (basset) {
    history_means_.resize(n);
    basset_.step_means(n, history_means_.data());
  }
  constexpr int kLanes = GrainFlight::kLanes;
  GrainState start[kLanes];
  BassetForce force[kLanes];
  GrainFlight::Result flight[kLanes];
  std::size_t p = 0;
  while (p < n) {
    // The next kLanes flying grains from p, and the index past the last.
    int lanes = 0;
    std::size_t end = p;
    for (; end < n && lanes < kLanes; ++end) {
      if (store_.resting[end]) continue;
      start[lanes] = {store_.position(end), store_.velocity(end), store_.spin(end)};
      force[lanes++] = basset_force(end, basset ? history_means_[end] : Vec3::Zero());
    }
    for (std::size_t q = end; q < std::min(n, end + kLanes); ++q) {
      if (store_.resting[q]) continue;
      flow_.prefetch(store_.position(q), needs_);
      if (basset) basset_.prefetch(q);
    }
    flight_.advance_lanes(start, force, lanes, setup_.dt, time_, flight);
    for (int lane = 0; p < end; ++p)
      advance_particle(p, store_.resting[p] ? nullptr : &flight[lane++]);
  }
}

void ParticleSystem::sort_by_place() {
  const std::size_t n = store_.size();
  constexpr double kCell = 2.0; // d
  const auto ncx = static_cast<std::uint64_t>(std::ceil(setup_.lx / kCell)) + 1;
  std::vector<std::uint64_t> key(n);
  for (std::size_t p = 0; p < n; ++p) {
    const double xw = store_.x[p] - setup_.lx * std::floor(store_.x[p] / setup_.lx);
    const double zw = store_.z[p] - setup_.lz * std::floor(store_.z[p] / setup_.lz);
    key[p] = static_cast<std::uint64_t>(zw / kCell) * ncx + static_cast<std::uint64_t>(xw / kCell);
  }
  std::vector<std::size_t> order(n);
  for (std::size_t p = 0; p < n; ++p)
    order[p] = p;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  store_.permute(order);
  basset_.permute(order);
}

void ParticleSystem::step() {
  if (step_ % kSortInterval == 0) sort_by_place();
  const std::size_t n = store_.size();
  std::vector<Vec3> start, end;
  if (setup_.collisions) {
    start.resize(n);
    for (std::size_t p = 0; p < n; ++p)
      start[p] = store_.position(p);
  }
  {
    // Free flight is the advance loop less the bed collisions timed inside it.
    const double bed_before = timers_.slot("bed_collision");
    const auto t0 = std::chrono::steady_clock::now();
    advance_all();
    timers_.slot("free_flight") += seconds_since(t0) - (timers_.slot("bed_collision") - bed_before);
  }
  stop_on_nonfinite_grains();
  const bool audit_due = setup_.audit_interval > 0 && (step_ + 1) % setup_.audit_interval == 0;
  if (setup_.collisions) {
    const double energy_before = audit_due ? GrainAudit::kinetic_energy(store_, comm_) : 0.0;
    {
      ScopedTimer timer(timers_.slot("particle_collision"));
      end.resize(n);
      for (std::size_t p = 0; p < n; ++p)
        end[p] = store_.position(p);
      GrainCollisions(*this).collide(start, end);
    }
    if (audit_due)
      audit_.record_collisions(energy_before, GrainAudit::kinetic_energy(store_, comm_));
  }
  time_ += setup_.dt;
  ++step_;
  if (nranks_ > 1) {
    ScopedTimer timer(timers_.slot("migration"));
    exchange_.migrate(store_, basset_);
  }
  // Without grain collisions grains pass through each other by design.
  if (audit_due)
    audit_.record_step(store_, setup_.collisions ? GrainCollisions(*this).deepest_overlap() : 0.0,
                       time_, comm_);
}

void ParticleSystem::stop_on_nonfinite_grains() const {
  // A NaN or inf (a flow gone bad, a step far too large) would spread through
  // the collision search and the statistics: stop now, on every rank, and say
  // which grain and when (exit 3).
  long long mine = 0;
  std::uint64_t first = 0;
  for (std::size_t p = 0; p < store_.size(); ++p)
    if (!store_.position(p).allFinite() || !store_.velocity(p).allFinite() ||
        !store_.spin(p).allFinite())
      if (mine++ == 0) first = store_.id[p];
  const long long bad = nranks_ > 1 ? Comm(comm_).sum(mine) : mine;
  if (bad == 0) return;
  throw NumericalError(
      std::to_string(bad) +
          " grain(s) with a non-finite state at t = " + short_number(time_ + setup_.dt) + " d/u*" +
          (mine > 0 ? " (grain " + std::to_string(first) + " among them)" : std::string()) +
          "; lower particles.dt, or check the flow the grains read",
      "particles.dt");
}

ParticleSystem::Counters ParticleSystem::counters() const {
  const Comm c(comm_);
  return {c.sum(counters_.bed_impacts), c.sum(counters_.particle_collisions),
          c.sum(counters_.rest_events), c.sum(counters_.double_collisions),
          c.sum(counters_.sub_step_hops)};
}

std::vector<Jump> ParticleSystem::gather_jumps() const {
  std::vector<double> mine;
  for (const Jump& j : jumps_) {
    const double rec[7] = {
        static_cast<double>(j.id),   j.start_time, j.height, j.length, j.mean_u, j.duration,
        static_cast<double>(j.index)};
    mine.insert(mine.end(), rec, rec + 7);
  }
  const std::vector<double> all = Comm(comm_).gather_to_root(mine);
  std::vector<Jump> out;
  for (std::size_t q = 0; q + 7 <= all.size(); q += 7)
    out.push_back({static_cast<std::uint64_t>(all[q]), all[q + 1], all[q + 2], all[q + 3],
                   all[q + 4], all[q + 5], static_cast<std::int64_t>(all[q + 6])});
  // Rank-independent order: by particle, then jump.
  std::sort(out.begin(), out.end(), [](const Jump& a, const Jump& b) {
    return std::tie(a.id, a.index) < std::tie(b.id, b.index);
  });
  return out;
}

std::vector<std::array<double, 10>> ParticleSystem::gather_states(std::uint64_t below) const {
  std::vector<double> mine;
  for (std::size_t p = 0; p < store_.size(); ++p)
    if (store_.id[p] < below) {
      const double rec[10] = {static_cast<double>(store_.id[p]),
                              store_.x[p],
                              store_.y[p],
                              store_.z[p],
                              store_.u[p],
                              store_.v[p],
                              store_.w[p],
                              store_.ox[p],
                              store_.oy[p],
                              store_.oz[p]};
      mine.insert(mine.end(), rec, rec + 10);
    }
  return Comm(comm_).gather_rows_by_id<10>(mine);
}

std::vector<std::array<double, 19>> ParticleSystem::gather_forces(std::uint64_t below) const {
  const ParticleParams& P = setup_.params;
  std::vector<double> mine;
  for (std::size_t p = 0; p < store_.size(); ++p) {
    if (store_.id[p] >= below) continue;
    const Vec3 x = store_.position(p), u = store_.velocity(p), spin = store_.spin(p);
    const FluidSample f = flow_.sample(x, time_, needs_);
    Vec3 parts[6] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                     Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    if (P.forces.has(Force::Weight)) parts[0] = submerged_weight(P);
    if (P.forces.has(Force::Drag)) parts[1] = P.drag_k((f.u - u).norm()) * (f.u - u);
    if (P.forces.has(Force::Lift)) parts[2] = lift_force(P, f, u);
    if (P.forces.has(Force::Magnus)) parts[3] = magnus_force(f, u, spin, P.magnus_form);
    parts[4] = fluid_inertia_force(P, f);
    if (P.forces.has(Force::Basset)) parts[5] = basset_coefficient_ * basset_.integral(p);
    mine.push_back(static_cast<double>(store_.id[p]));
    for (const Vec3& v : parts)
      mine.insert(mine.end(), {v.x(), v.y(), v.z()});
  }
  return Comm(comm_).gather_rows_by_id<19>(mine);
}

double ParticleSystem::mean_fluid_u(double height) const {
  constexpr int nx = 16, nz = 8;
  if (flow_.steady_and_uniform())
    return flow_.sample(Vec3(0.0, height, 0.0), time_, kVelocityOnly).u.x();
  double sum = 0.0;
  for (int k = 0; k < nz; ++k) {
    const double z = (k + 0.5) * setup_.lz / nz;
    if (!exchange_.owns(z)) continue;
    for (int i = 0; i < nx; ++i)
      sum += flow_.sample(Vec3((i + 0.5) * setup_.lx / nx, height, z), time_, kVelocityOnly).u.x();
  }
  return Comm(comm_).sum(sum) / (nx * nz);
}

void ParticleSystem::gather_positions(std::vector<std::uint64_t>& ids, std::vector<double>& x,
                                      std::vector<double>& z) const {
  std::vector<double> mine;
  for (std::size_t p = 0; p < store_.size(); ++p) {
    mine.push_back(static_cast<double>(store_.id[p]));
    mine.push_back(store_.x[p]);
    mine.push_back(store_.z[p]);
  }
  const std::vector<double> all = Comm(comm_).gather_to_root(mine);
  // Ordered by id, so sums over particles do not depend on the rank count.
  std::vector<std::size_t> order(all.size() / 3);
  for (std::size_t q = 0; q < order.size(); ++q)
    order[q] = q;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return all[3 * a] < all[3 * b]; });
  ids.clear(), x.clear(), z.clear();
  for (const std::size_t q : order) {
    ids.push_back(static_cast<std::uint64_t>(all[3 * q]));
    x.push_back(all[3 * q + 1]);
    z.push_back(all[3 * q + 2]);
  }
}

} // namespace salto
