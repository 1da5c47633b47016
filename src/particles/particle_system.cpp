#include "particles/particle_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "core/mpi_comm.hpp"
#include "particles/drag.hpp"
#include "particles/hard_sphere_collision.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/rotational_drag.hpp"
#include "particles/rough_bed.hpp"

namespace salto {

namespace {
constexpr double kContactLevel = 0.5; // centre height of a grain touching a crest

// phi1 = (1 - e^-z)/z and phi2 = (z - 1 + e^-z)/z^2, with their series near 0.
void exponential_factors(double z, double& phi1, double& phi2) {
  if (z < 1e-4) {
    phi1 = 1.0 - z / 2.0 + z * z / 6.0;
    phi2 = 0.5 - z / 6.0 + z * z / 24.0;
  } else {
    const double em1 = -std::expm1(-z);
    phi1 = em1 / z;
    phi2 = (z - em1) / (z * z);
  }
}

// Exact solution over h of du/dt = k (u_f - u) + a with k, u_f, a frozen:
// stable and exact however small 1/k is against h.
void relax(const Vec3& x0, const Vec3& u0, const Vec3& uf, double k, const Vec3& a, double h,
           Vec3& x, Vec3& u) {
  double phi1, phi2;
  exponential_factors(k * h, phi1, phi2);
  const double decay = k * h * phi1; // 1 - e^{-kh}
  u = u0 + (uf - u0) * decay + a * (h * phi1);
  x = x0 + u0 * h + (uf - u0) * (h * (1.0 - phi1)) + a * (h * h * phi2);
}

Vec3 relax_spin(const Vec3& s0, const Vec3& fluid_rotation, double rate, double h) {
  return s0 + (fluid_rotation - s0) * (-std::expm1(-rate * h));
}
} // namespace

ParticleSystem::ParticleSystem(const ParticleRunSetup& setup, const FlowSampler& flow,
                               MPI_Comm comm)
    : setup_(setup), flow_(flow), comm_(comm),
      basset_(setup.basset_method, setup.params.basset_window, setup.dt,
              setup.params.basset_initial_slip),
      rng_(setup.seed), basset_coefficient_(9.0 / std::sqrt(M_PI * setup.params.re_star())) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &nranks_);
  if (!setup.slab_bounds.empty() &&
      setup.slab_bounds.size() != static_cast<std::size_t>(nranks_) + 1)
    throw std::logic_error("ParticleRunSetup::slab_bounds needs nranks + 1 entries");
  needs_ = sample_needs(setup.params);
}

int ParticleSystem::owner_of(double z) const {
  const double zw = z - setup_.lz * std::floor(z / setup_.lz);
  if (setup_.slab_bounds.empty())
    return std::min(nranks_ - 1, static_cast<int>(zw / setup_.lz * nranks_));
  const auto it = std::upper_bound(setup_.slab_bounds.begin(), setup_.slab_bounds.end(), zw);
  return std::clamp(static_cast<int>(it - setup_.slab_bounds.begin()) - 1, 0, nranks_ - 1);
}

void ParticleSystem::add_particle(std::uint64_t id, const Vec3& x, const Vec3& u,
                                  const Vec3& spin) {
  if (owner_of(x.z()) != rank_) return;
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
  basset_.reset(p, flow_.sample(x, time_, needs_).u - u);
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

ParticleSystem::Flight ParticleSystem::free_flight(std::size_t p, const Vec3& x0, const Vec3& u0,
                                                   const Vec3& spin0, double h, double t) const {
  const ParticleParams& P = setup_.params;
  const double inertia = P.inertia();
  const bool drag = P.forces.has(Force::Drag), lift = P.forces.has(Force::Lift),
             magnus = P.forces.has(Force::Magnus), weight = P.forces.has(Force::Weight),
             fluid_inertia =
                 P.forces.has(Force::FluidAcceleration) || P.forces.has(Force::AddedMass);
  // The history force is held at its value at the start of the step.
  const Vec3 basset =
      P.forces.has(Force::Basset) ? Vec3(basset_coefficient_ * basset_.integral(p)) : Vec3::Zero();
  const double re_star = P.re_star();
  auto rates = [&](const FluidSample& f, const Vec3& u, const Vec3& spin, double& k, Vec3& a,
                   double& spin_rate) {
    Vec3 force = basset;
    if (weight) force += submerged_weight(P);
    if (lift) force += lift_force(P, f, u);
    if (magnus) force += magnus_force(f, u, spin);
    if (fluid_inertia) force += fluid_inertia_force(P, f);
    a = force / inertia;
    k = drag ? drag_factor((f.u - u).norm(), re_star) / inertia : 0.0;
    spin_rate = P.spin ? spin_relaxation_rate(relative_spin(f, spin).norm(), re_star, P.s()) : 0.0;
  };
  // Exponential Heun: predict with the rates at the start, correct with the
  // mean of the start and predicted rates (second order for smooth flow).
  const FluidSample f0 = flow_.sample(x0, t, needs_);
  double k0, r0;
  Vec3 a0;
  rates(f0, u0, spin0, k0, a0, r0);
  Flight out;
  relax(x0, u0, f0.u, k0, a0, h, out.x, out.u);
  out.spin = relax_spin(spin0, 0.5 * f0.vorticity, r0, h);
  const FluidSample f1 = flow_.sample(out.x, t + h, needs_);
  double k1, r1;
  Vec3 a1;
  rates(f1, out.u, out.spin, k1, a1, r1);
  relax(x0, u0, 0.5 * (f0.u + f1.u), 0.5 * (k0 + k1), 0.5 * (a0 + a1), h, out.x, out.u);
  out.spin = relax_spin(spin0, 0.25 * (f0.vorticity + f1.vorticity), 0.5 * (r0 + r1), h);
  out.slip_end = f1.u - out.u;
  return out;
}

void ParticleSystem::record_jump_end(std::size_t p, double t_impact) {
  const double duration = t_impact - store_.jump_t0[p];
  if (store_.jump_steps[p] > 0 && duration > 0.0) {
    Jump j{store_.id[p],
           store_.jump_t0[p],
           store_.jump_max_y[p] - kContactLevel,
           store_.x[p] - store_.jump_x0[p],
           store_.jump_u_sum[p] / duration,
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

void ParticleSystem::bed_impact(std::size_t p, Vec3& x, Vec3& u, Vec3& spin, double t_impact) {
  ScopedTimer timer(timers_.slot("bed_collision"));
  const ParticleParams& P = setup_.params;
  store_.set_position(p, x);
  record_jump_end(p, t_impact);
  SphereState grain{u, spin};
  const BedImpact impact = rough_bed_rebound(grain, P.restitution, P.friction, P.pocket_angle, rng_,
                                             store_.id[p], static_cast<std::uint64_t>(step_),
                                             static_cast<std::uint64_t>(store_.bed_impacts[p]));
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
  store_.jump_u_sum[p] = 0.0;
  store_.jump_steps[p] = 0;
  if (u.y() < P.rest_speed) come_to_rest(p, x, u, spin);
  if (P.forces.has(Force::Basset) && P.basset_reset == BassetReset::AtCollision)
    basset_.reset(p, flow_.sample(x, t_impact, needs_).u - u);
}

void ParticleSystem::advance_particle(std::size_t p) {
  Vec3 x = store_.position(p), u = store_.velocity(p), spin = store_.spin(p);
  if (store_.resting[p]) {
    if (time_ + 1e-12 < store_.rest_until[p]) return;
    // Re-entrainment: the grain is launched again from the bed.
    store_.resting[p] = 0;
    u = setup_.launch_velocity;
    spin.setZero();
    store_.jump_t0[p] = time_;
    store_.jump_x0[p] = x.x();
    store_.jump_max_y[p] = x.y();
    store_.jump_u_sum[p] = 0.0;
    store_.jump_steps[p] = 0;
    if (setup_.params.forces.has(Force::Basset))
      basset_.reset(p, flow_.sample(x, time_, needs_).u - u);
  }
  double t = time_, h_left = setup_.dt;
  Vec3 slip_end = Vec3::Zero();
  // Fluid impulse over the free-flight parts of the step (two-way coupling).
  Vec3 impulse = Vec3::Zero();
  const Vec3 weight =
      setup_.params.forces.has(Force::Weight) ? submerged_weight(setup_.params) : Vec3::Zero();
  const double s = setup_.params.s();
  for (int sub = 0; sub < 8 && h_left > 1e-14; ++sub) {
    const Flight f = free_flight(p, x, u, spin, h_left, t);
    slip_end = f.slip_end;
    if (f.x.y() >= kContactLevel) {
      if (impulse_sink_) impulse += s * (f.u - u) - weight * h_left;
      store_.jump_u_sum[p] += 0.5 * (u.x() + f.u.x()) * h_left;
      x = f.x, u = f.u, spin = f.spin;
      store_.jump_max_y[p] = std::max(store_.jump_max_y[p], x.y());
      t += h_left;
      h_left = 0.0;
      break;
    }
    // The centre crosses the contact level inside the step: go back to the crossing.
    const double dy = x.y() - f.x.y();
    const double lambda = dy > 0.0 ? std::clamp((x.y() - kContactLevel) / dy, 0.0, 1.0) : 0.0;
    const Vec3 xc = x + lambda * (f.x - x), uc = u + lambda * (f.u - u);
    const Vec3 sc = spin + lambda * (f.spin - spin);
    store_.jump_u_sum[p] += 0.5 * (u.x() + uc.x()) * lambda * h_left;
    if (impulse_sink_) impulse += s * (uc - u) - weight * (lambda * h_left);
    t += lambda * h_left;
    h_left -= lambda * h_left;
    x = xc, u = uc, spin = sc;
    ++store_.jump_steps[p];
    bed_impact(p, x, u, spin, t);
    if (store_.resting[p]) break;
  }
  ++store_.jump_steps[p];
  store_.set_position(p, x);
  store_.set_velocity(p, u);
  store_.set_spin(p, spin);
  if (setup_.params.forces.has(Force::Basset) && !store_.resting[p]) basset_.push(p, slip_end);
  if (impulse_sink_) impulse_sink_(x, impulse);
}

void ParticleSystem::step() {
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
    for (std::size_t p = 0; p < n; ++p)
      advance_particle(p);
    timers_.slot("free_flight") += seconds_since(t0) - (timers_.slot("bed_collision") - bed_before);
  }
  if (setup_.collisions) {
    ScopedTimer timer(timers_.slot("particle_collision"));
    end.resize(n);
    for (std::size_t p = 0; p < n; ++p)
      end[p] = store_.position(p);
    particle_collisions(start, end);
  }
  time_ += setup_.dt;
  ++step_;
  if (nranks_ > 1) {
    ScopedTimer timer(timers_.slot("migration"));
    migrate();
  }
}

void ParticleSystem::particle_collisions(const std::vector<Vec3>& start,
                                         const std::vector<Vec3>& end) {
  const ParticleParams& P = setup_.params;
  const double h = setup_.dt;
  const std::size_t n_own = store_.size();
  // Candidates: own grains, then copies of the neighbours' grains near the slab faces.
  std::vector<Candidate> c(n_own);
  double max_disp = 0.0;
  for (std::size_t p = 0; p < n_own; ++p) {
    c[p] = {start[p], (end[p] - start[p]) / h, store_.velocity(p), store_.spin(p), store_.id[p]};
    max_disp = std::max(max_disp, (end[p] - start[p]).norm());
  }
  max_disp = Comm(comm_).max(max_disp);
  const double cutoff = 1.0 + 2.0 * max_disp;
  // Copies of the neighbours' grains near the slab faces; three cut-offs deep so
  // a chain of earlier events decides the same way on both sides.
  const std::vector<Candidate> ghosts = exchange_band(c, 3.0 * cutoff);
  c.insert(c.end(), ghosts.begin(), ghosts.end());
  std::vector<Vec3> x0(c.size());
  for (std::size_t q = 0; q < c.size(); ++q)
    x0[q] = c[q].x0;
  const PeriodicBox box{setup_.lx, setup_.lz};
  const auto pairs = neighbour_pairs(x0, box, cutoff);
  // Contact times of the straight-line paths over the step.
  struct Event {
    double tau;
    std::uint64_t id_a, id_b;
    int a, b;
  };
  std::vector<Event> events;
  for (const auto& [i0, j0] : pairs) {
    const int i = c[i0].id < c[j0].id ? i0 : j0, j = c[i0].id < c[j0].id ? j0 : i0;
    const Vec3 r = box.minimum_image(c[j].x0 - c[i].x0);
    const Vec3 v = c[j].xbar_velocity - c[i].xbar_velocity;
    const double a = v.squaredNorm(), b = r.dot(v), cc = r.squaredNorm() - 1.0;
    double tau = -1.0;
    if (cc < 0.0) {
      tau = 0.0; // overlapping already: collide now if approaching, else separate below
    } else if (b < 0.0 && a > 0.0) {
      const double disc = b * b - a * cc;
      if (disc >= 0.0) tau = (-b - std::sqrt(disc)) / a;
    }
    if (tau < 0.0 || tau > h) continue;
    // Oriented by id (i has the smaller), so every rank computes it the same way round.
    events.push_back({tau, c[i].id, c[j].id, i, j});
  }
  // Time order, ties broken by ids, so every rank takes the same decisions.
  std::sort(events.begin(), events.end(), [](const Event& l, const Event& r) {
    return std::tie(l.tau, l.id_a, l.id_b) < std::tie(r.tau, r.id_a, r.id_b);
  });
  std::vector<char> used(c.size(), 0);
  for (const Event& ev : events) {
    if (used[ev.a] || used[ev.b]) continue; // one collision per grain per step
    used[ev.a] = used[ev.b] = 1;
    const Vec3 xa = c[ev.a].x0 + c[ev.a].xbar_velocity * ev.tau;
    const Vec3 xb = c[ev.b].x0 + c[ev.b].xbar_velocity * ev.tau;
    const Vec3 r = box.minimum_image(xb - xa);
    const double dist = r.norm();
    if (dist <= 0.0) continue;
    const Vec3 n = r / dist;
    SphereState sa{c[ev.a].u, c[ev.a].spin}, sb{c[ev.b].u, c[ev.b].spin};
    const bool approaching = n.dot(sa.velocity - sb.velocity) > 0.0;
    if (approaching) binary_collision(sa, sb, n, P.restitution, P.friction);
    // Push overlapping pairs apart so no overlap persists.
    const double overlap = std::max(0.0, 1.0 - dist);
    for (auto [q, s, sign] : {std::tuple{ev.a, sa, -1.0}, std::tuple{ev.b, sb, 1.0}}) {
      if (q >= static_cast<int>(n_own)) continue; // a copy: its owner applies it
      const auto p = static_cast<std::size_t>(q);
      const Vec3 xq = (q == ev.a ? xa : xb) + sign * 0.5 * overlap * n;
      Vec3 x_end = xq + s.velocity * (h - ev.tau);
      store_.set_velocity(p, s.velocity);
      store_.set_spin(p, s.spin);
      if (approaching) {
        ++store_.collisions[p];
        ++counters_.particle_collisions;
      }
      Vec3 u = s.velocity, spin = s.spin;
      if (x_end.y() < kContactLevel) {
        // The collision drove it into the bed: it rebounds there instead.
        x_end.y() = kContactLevel;
        store_.set_position(p, x_end);
        if (u.y() < 0.0) bed_impact(p, x_end, u, spin, time_ + h);
        store_.set_velocity(p, u);
        store_.set_spin(p, spin);
      }
      store_.set_position(p, x_end);
      store_.jump_max_y[p] = std::max(store_.jump_max_y[p], x_end.y());
      if (approaching && P.forces.has(Force::Basset) && P.basset_reset == BassetReset::AtCollision)
        basset_.reset(p, flow_.sample(x_end, time_ + h, needs_).u - u);
    }
  }
  resolve_overlaps();
}

void ParticleSystem::resolve_overlaps() {
  // A grain touching several others takes one collision per step; what is left
  // overlapping at the end of the step is pushed apart here: each grain of a
  // pair moves half the overlap along the line of centres (all of it when the
  // bed stops its partner), and pairs still approaching get the collision
  // impulse. Each sweep works from the state at its start (Jacobi) with the
  // pairs in id order, so every rank count gives the same sums.
  const ParticleParams& P = setup_.params;
  const PeriodicBox box{setup_.lx, setup_.lz};
  const std::size_t n_own = store_.size();
  for (int sweep = 0; sweep < 16; ++sweep) {
    std::vector<Candidate> c(n_own);
    for (std::size_t p = 0; p < n_own; ++p)
      c[p] = {store_.position(p), Vec3::Zero(), store_.velocity(p), store_.spin(p), store_.id[p]};
    const std::vector<Candidate> ghosts = exchange_band(c, 1.0);
    c.insert(c.end(), ghosts.begin(), ghosts.end());
    std::vector<Vec3> pos(c.size());
    for (std::size_t q = 0; q < c.size(); ++q)
      pos[q] = c[q].x0;
    auto pairs = neighbour_pairs(pos, box, 1.0);
    const long long found = Comm(comm_).sum(static_cast<long long>(pairs.size()));
    if (found == 0) break;
    std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
      return std::minmax(c[a.first].id, c[a.second].id) <
             std::minmax(c[b.first].id, c[b.second].id);
    });
    std::vector<Vec3> dx(n_own, Vec3::Zero()), du(n_own, Vec3::Zero()), dw(n_own, Vec3::Zero());
    std::vector<int> hits(n_own, 0);
    for (const auto& [i0, j0] : pairs) {
      // Orient each pair by id so both ranks compute it the same way.
      const bool swap = c[i0].id > c[j0].id;
      const int i = swap ? j0 : i0, j = swap ? i0 : j0;
      Vec3 r = box.minimum_image(c[j].x0 - c[i].x0);
      const double dist = r.norm();
      const Vec3 n = dist > 1e-12 ? Vec3(r / dist) : Vec3::UnitX();
      const Vec3 push = (1.0 - dist + 1e-9) * n;
      const bool i_blocked = c[i].x0.y() - 0.5 * push.y() < kContactLevel;
      const bool j_blocked = c[j].x0.y() + 0.5 * push.y() < kContactLevel;
      const double share_i = i_blocked ? 0.0 : (j_blocked ? 1.0 : 0.5);
      const double share_j = j_blocked ? 0.0 : (i_blocked ? 1.0 : 0.5);
      SphereState si{c[i].u, c[i].spin}, sj{c[j].u, c[j].spin};
      const bool approaching = n.dot(si.velocity - sj.velocity) > 0.0;
      if (approaching) binary_collision(si, sj, n, P.restitution, P.friction);
      if (i < static_cast<int>(n_own)) {
        dx[i] -= share_i * push;
        du[i] += si.velocity - c[i].u;
        dw[i] += si.spin - c[i].spin;
        hits[i] += approaching;
      }
      if (j < static_cast<int>(n_own)) {
        dx[j] += share_j * push;
        du[j] += sj.velocity - c[j].u;
        dw[j] += sj.spin - c[j].spin;
        hits[j] += approaching;
      }
    }
    for (std::size_t p = 0; p < n_own; ++p) {
      if (dx[p].isZero(0.0) && hits[p] == 0) continue;
      Vec3 x = store_.position(p) + dx[p];
      x.y() = std::max(x.y(), kContactLevel);
      store_.set_position(p, x);
      store_.set_velocity(p, store_.velocity(p) + du[p]);
      store_.set_spin(p, store_.spin(p) + dw[p]);
      store_.collisions[p] += hits[p];
      counters_.particle_collisions += hits[p];
    }
  }
}

std::vector<ParticleSystem::Candidate>
ParticleSystem::exchange_band(const std::vector<Candidate>& own, double band) const {
  std::vector<Candidate> ghosts;
  if (nranks_ == 1) return ghosts;
  const double slab = setup_.lz / nranks_;
  const bool given = !setup_.slab_bounds.empty();
  const double z_lo = given ? setup_.slab_bounds[rank_] : rank_ * slab;
  const double z_hi = given ? setup_.slab_bounds[rank_ + 1] : z_lo + slab;
  constexpr int kRec = 13;
  std::vector<double> to_down, to_up;
  for (const Candidate& q : own) {
    const double zw = q.x0.z() - setup_.lz * std::floor(q.x0.z() / setup_.lz);
    const double rec[kRec] = {q.x0.x(),
                              q.x0.y(),
                              q.x0.z(),
                              q.xbar_velocity.x(),
                              q.xbar_velocity.y(),
                              q.xbar_velocity.z(),
                              q.u.x(),
                              q.u.y(),
                              q.u.z(),
                              q.spin.x(),
                              q.spin.y(),
                              q.spin.z(),
                              static_cast<double>(q.id)};
    if (zw - z_lo < band) to_down.insert(to_down.end(), rec, rec + kRec);
    if (z_hi - zw < band) to_up.insert(to_up.end(), rec, rec + kRec);
  }
  const int up = (rank_ + 1) % nranks_, down = (rank_ + nranks_ - 1) % nranks_;
  auto exchange = [&](const std::vector<double>& send, int dest, int src) {
    int ns = static_cast<int>(send.size()), nr = 0;
    MPI_Sendrecv(&ns, 1, MPI_INT, dest, 21, &nr, 1, MPI_INT, src, 21, comm_, MPI_STATUS_IGNORE);
    std::vector<double> recv(nr);
    MPI_Sendrecv(send.data(), ns, MPI_DOUBLE, dest, 22, recv.data(), nr, MPI_DOUBLE, src, 22, comm_,
                 MPI_STATUS_IGNORE);
    return recv;
  };
  const std::vector<double> from_up = exchange(to_down, down, up);
  const std::vector<double> from_down = exchange(to_up, up, down);
  for (const auto* buf : {&from_up, &from_down})
    for (std::size_t q = 0; q + kRec <= buf->size(); q += kRec) {
      const double* r = buf->data() + q;
      const auto id = static_cast<std::uint64_t>(r[12]);
      bool dup = false; // with two ranks the one neighbour sends both faces
      for (const Candidate& g : ghosts)
        dup = dup || g.id == id;
      if (!dup)
        ghosts.push_back({Vec3(r[0], r[1], r[2]), Vec3(r[3], r[4], r[5]), Vec3(r[6], r[7], r[8]),
                          Vec3(r[9], r[10], r[11]), id});
    }
  return ghosts;
}

void ParticleSystem::migrate() {
  const std::size_t n = store_.size();
  std::vector<std::vector<double>> out(nranks_);
  std::vector<char> leaving(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const int owner = owner_of(store_.z[p]);
    if (owner == rank_) continue;
    leaving[p] = 1;
    store_.pack(p, out[owner]);
    basset_.pack(p, out[owner]);
  }
  std::vector<int> send_counts(nranks_), recv_counts(nranks_), sdispl(nranks_), rdispl(nranks_);
  for (int r = 0; r < nranks_; ++r)
    send_counts[r] = static_cast<int>(out[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_);
  std::vector<double> send, recv;
  for (int r = 0, s = 0, q = 0; r < nranks_; ++r) {
    sdispl[r] = s;
    rdispl[r] = q;
    s += send_counts[r];
    q += recv_counts[r];
    send.insert(send.end(), out[r].begin(), out[r].end());
  }
  recv.resize(static_cast<std::size_t>(rdispl[nranks_ - 1] + recv_counts[nranks_ - 1]));
  MPI_Alltoallv(send.data(), send_counts.data(), sdispl.data(), MPI_DOUBLE, recv.data(),
                recv_counts.data(), rdispl.data(), MPI_DOUBLE, comm_);
  // Compact the staying particles, then append the arrivals.
  std::size_t keep = 0;
  for (std::size_t p = 0; p < n; ++p)
    if (!leaving[p]) {
      store_.copy(p, keep);
      basset_.copy(p, keep);
      ++keep;
    }
  const std::size_t rec = ParticleStore::kRecord + basset_.doubles_per_particle();
  const std::size_t arrivals = recv.size() / rec;
  store_.resize(keep + arrivals);
  basset_.resize(keep + arrivals);
  for (std::size_t a = 0; a < arrivals; ++a) {
    store_.unpack(keep + a, recv.data() + a * rec);
    basset_.unpack(keep + a, recv.data() + a * rec + ParticleStore::kRecord);
  }
  // Vectors shrink only logically: resize keeps capacity.
  store_.resize(keep + arrivals);
}

ParticleSystem::Counters ParticleSystem::counters() const {
  const Comm c(comm_);
  return {c.sum(counters_.bed_impacts), c.sum(counters_.particle_collisions),
          c.sum(counters_.rest_events), c.sum(counters_.double_collisions)};
}

std::vector<double> ParticleSystem::gather_to_root(const std::vector<double>& mine) const {
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nranks_), displs(nranks_);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<double> all;
  if (rank_ == 0) {
    int total = 0;
    for (int r = 0; r < nranks_; ++r)
      displs[r] = total, total += counts[r];
    all.resize(total);
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              comm_);
  return all;
}

std::vector<Jump> ParticleSystem::gather_jumps() const {
  std::vector<double> mine;
  for (const Jump& j : jumps_) {
    const double rec[7] = {
        static_cast<double>(j.id),   j.start_time, j.height, j.length, j.mean_u, j.duration,
        static_cast<double>(j.index)};
    mine.insert(mine.end(), rec, rec + 7);
  }
  const std::vector<double> all = gather_to_root(mine);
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
  const std::vector<double> all = gather_to_root(mine);
  std::vector<std::array<double, 10>> rows(all.size() / 10);
  for (std::size_t q = 0; q < rows.size(); ++q)
    std::copy(all.begin() + 10 * q, all.begin() + 10 * q + 10, rows[q].begin());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  return rows;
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
    if (P.forces.has(Force::Drag))
      parts[1] = drag_factor((f.u - u).norm(), P.re_star()) * (f.u - u);
    if (P.forces.has(Force::Lift)) parts[2] = lift_force(P, f, u);
    if (P.forces.has(Force::Magnus)) parts[3] = magnus_force(f, u, spin);
    parts[4] = fluid_inertia_force(P, f);
    if (P.forces.has(Force::Basset)) parts[5] = basset_coefficient_ * basset_.integral(p);
    mine.push_back(static_cast<double>(store_.id[p]));
    for (const Vec3& v : parts)
      mine.insert(mine.end(), {v.x(), v.y(), v.z()});
  }
  const std::vector<double> all = gather_to_root(mine);
  std::vector<std::array<double, 19>> rows(all.size() / 19);
  for (std::size_t q = 0; q < rows.size(); ++q)
    std::copy(all.begin() + 19 * q, all.begin() + 19 * q + 19, rows[q].begin());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  return rows;
}

void ParticleSystem::gather_positions(std::vector<std::uint64_t>& ids, std::vector<double>& x,
                                      std::vector<double>& z) const {
  std::vector<double> mine;
  for (std::size_t p = 0; p < store_.size(); ++p) {
    mine.push_back(static_cast<double>(store_.id[p]));
    mine.push_back(store_.x[p]);
    mine.push_back(store_.z[p]);
  }
  const std::vector<double> all = gather_to_root(mine);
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
