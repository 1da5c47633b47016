#include "particles/grain_collisions.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>

#include "core/mpi_comm.hpp"
#include "particles/cell_list.hpp"
#include "particles/hard_sphere_collision.hpp"
#include "particles/particle_system.hpp"

namespace salto {

namespace {
// x0, mean velocity, u, spin, changed, id (last: band_copies reads it there)
constexpr std::size_t kCandidateRecord = 14;
} // namespace

std::vector<GrainCollisions::Candidate>
GrainCollisions::copies_near_faces(const std::vector<Candidate>& own, double band) const {
  std::vector<Candidate> copies;
  if (g_.nranks_ == 1) return copies;
  std::vector<double> records;
  for (const Candidate& q : own)
    if (g_.exchange_.near_faces(q.x0.z(), band))
      records.insert(records.end(),
                     {q.x0.x(), q.x0.y(), q.x0.z(), q.xbar_velocity.x(), q.xbar_velocity.y(),
                      q.xbar_velocity.z(), q.u.x(), q.u.y(), q.u.z(), q.spin.x(), q.spin.y(),
                      q.spin.z(), q.changed ? 1.0 : 0.0, static_cast<double>(q.id)});
  const std::vector<double> in = g_.exchange_.band_copies(records, kCandidateRecord, band);
  for (std::size_t q = 0; q + kCandidateRecord <= in.size(); q += kCandidateRecord) {
    const double* r = in.data() + q;
    copies.push_back({Vec3(r[0], r[1], r[2]), Vec3(r[3], r[4], r[5]), Vec3(r[6], r[7], r[8]),
                      Vec3(r[9], r[10], r[11]), static_cast<std::uint64_t>(r[13]), r[12] != 0.0});
  }
  return copies;
}

std::vector<GrainCollisions::Candidate> GrainCollisions::own_grains() const {
  std::vector<Candidate> c(g_.store_.size());
  for (std::size_t p = 0; p < c.size(); ++p)
    c[p] = {g_.store_.position(p), Vec3::Zero(), g_.store_.velocity(p), g_.store_.spin(p),
            g_.store_.id[p]};
  return c;
}

std::vector<GrainCollisions::Candidate> GrainCollisions::grains_with_copies(double band) const {
  std::vector<Candidate> c = own_grains();
  const std::vector<Candidate> ghosts = copies_near_faces(c, band);
  c.insert(c.end(), ghosts.begin(), ghosts.end());
  return c;
}

std::vector<Vec3> GrainCollisions::start_positions(const std::vector<Candidate>& c) {
  std::vector<Vec3> x0(c.size());
  for (std::size_t q = 0; q < c.size(); ++q)
    x0[q] = c[q].x0;
  return x0;
}

std::vector<GrainCollisions::CollisionEvent>
GrainCollisions::contact_events(const std::vector<Candidate>& c,
                                const std::vector<std::pair<int, int>>& pairs,
                                const PeriodicBox& box, double h) {
  std::vector<CollisionEvent> events;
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
  std::sort(events.begin(), events.end(), [](const CollisionEvent& l, const CollisionEvent& r) {
    return std::tie(l.tau, l.id_a, l.id_b) < std::tie(r.tau, r.id_a, r.id_b);
  });
  return events;
}

void GrainCollisions::collide(const std::vector<Vec3>& start, const std::vector<Vec3>& end) {
  const ParticleParams& P = g_.setup_.params;
  const double h = g_.setup_.dt;
  const std::size_t n_own = g_.store_.size();
  // Candidates: own grains, then copies of the neighbours' grains near the slab faces.
  std::vector<Candidate> c(n_own);
  double max_disp = 0.0;
  for (std::size_t p = 0; p < n_own; ++p) {
    c[p] = {start[p], (end[p] - start[p]) / h, g_.store_.velocity(p), g_.store_.spin(p),
            g_.store_.id[p]};
    max_disp = std::max(max_disp, (end[p] - start[p]).norm());
  }
  max_disp = Comm(g_.comm_).max(max_disp);
  const double cutoff = 1.0 + 2.0 * max_disp;
  // Copies of the neighbours' grains near the slab faces; three cut-offs deep so
  // a chain of earlier events decides the same way on both sides.
  const std::vector<Candidate> ghosts = copies_near_faces(c, 3.0 * cutoff);
  c.insert(c.end(), ghosts.begin(), ghosts.end());
  const PeriodicBox box{g_.setup_.lx, g_.setup_.lz};
  // The table of the contact search serves the overlaps at the end of the
  // step as well: a pair within 1 there was within 1 + 2 max_disp at the
  // start (a hair more, for rounding, changes no contact).
  NearbyGrains nearby{std::make_unique<CellTable>(start_positions(c), box, cutoff * (1.0 + 1e-12)),
                      {},
                      start,
                      max_disp};
  const auto pairs = nearby.table->pairs();
  const auto events = contact_events(c, pairs, box, h);
  for (const auto& [i, j] : pairs)
    if (std::max(i, j) < static_cast<int>(n_own)) nearby.own_pairs.emplace_back(i, j);
  std::vector<char> used(c.size(), 0);
  for (const CollisionEvent& ev : events) {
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
    if (approaching) binary_collision(sa, sb, n, P.impact_restitution(), P.friction);
    // Push overlapping pairs apart so no overlap persists.
    const double overlap = std::max(0.0, 1.0 - dist);
    for (auto [q, s, sign] : {std::tuple{ev.a, sa, -1.0}, std::tuple{ev.b, sb, 1.0}}) {
      if (q >= static_cast<int>(n_own)) continue; // a copy: its owner applies it
      const auto p = static_cast<std::size_t>(q);
      // The grain keeps the path it flew (bed rebounds included: the chord
      // from start to end is not it) and adds what the collision changed over
      // the rest of the step; at constant velocity this is xq + u' (h - tau).
      const Vec3 x_end = end[p] + (s.velocity - c[q].u) * (h - ev.tau) + sign * 0.5 * overlap * n;
      take_collision(p, s, x_end, approaching);
    }
  }
  resolve_overlaps(nearby);
}

void GrainCollisions::take_collision(std::size_t p, const SphereState& s, Vec3 x_end,
                                     bool approaching) {
  const ParticleParams& P = g_.setup_.params;
  const double h = g_.setup_.dt;
  g_.store_.set_velocity(p, s.velocity);
  g_.store_.set_spin(p, s.spin);
  if (approaching) {
    ++g_.store_.collisions[p];
    ++g_.counters_.particle_collisions;
  }
  Vec3 u = s.velocity, spin = s.spin;
  if (x_end.y() < kContactLevel) {
    // The collision drove it into the bed: it rebounds there instead.
    x_end.y() = kContactLevel;
    g_.store_.set_position(p, x_end);
    if (u.y() < 0.0) {
      // A jump begun at a bed rebound inside this step is not resolved by
      // the step: the collision was found on the step's chord, which does
      // not tell whether it came before or after that rebound, and the
      // end point carries the chord's displacement and the overlap push
      // (in a dense group such a hop read up to 10^4 u* as L/T). It is
      // one bed contact with this rebound, not a jump.
      if (g_.store_.jump_t0[p] > g_.time_) {
        g_.store_.jump_steps[p] = 0;
        ++g_.counters_.sub_step_hops;
      }
      g_.bed_impact(p, x_end, u, spin, g_.time_ + h, 0.0);
    }
    g_.store_.set_velocity(p, u);
    g_.store_.set_spin(p, spin);
  }
  g_.store_.set_position(p, x_end);
  g_.store_.jump_max_y[p] = std::max(g_.store_.jump_max_y[p], x_end.y());
  if (approaching && P.restarts_history_at_impacts())
    g_.basset_.reset(p,
                     P.history_variable(g_.flow_.sample(x_end, g_.time_ + h, kVelocityOnly).u, u));
}

double GrainCollisions::deepest_overlap() const {
  const std::vector<Vec3> pos = start_positions(grains_with_copies(1.0));
  const PeriodicBox box{g_.setup_.lx, g_.setup_.lz};
  double overlap = 0.0;
  for (const auto& [i, j] : neighbour_pairs(pos, box, 1.0))
    overlap = std::max(overlap, 1.0 - box.minimum_image(pos[j] - pos[i]).norm());
  return overlap;
}

void GrainCollisions::resolve_overlaps(NearbyGrains& nearby) {
  // A grain touching several others takes one collision per step; what is left
  // overlapping at the end of the step is pushed apart here: each grain of a
  // pair moves half the overlap along the line of centres (all of it when the
  // bed stops its partner), and pairs still approaching get the collision
  // impulse. Each sweep works from the state at its start (Jacobi) with the
  // pairs in id order, so every rank count gives the same sums. After the
  // first, a sweep looks only at pairs with a grain the last one changed: a
  // pair of unchanged grains would do again what it did (nothing, or it
  // would have changed one of them). The pairs come from the contact
  // search's table while no grain has moved further than it allows.
  const PeriodicBox box{g_.setup_.lx, g_.setup_.lz};
  const std::size_t n_own = g_.store_.size();
  std::vector<char> changed_own(n_own, 1);
  std::vector<Candidate> c = own_grains();
  OverlapPushes sums{std::vector<Vec3>(n_own, Vec3::Zero()),
                     std::vector<Vec3>(n_own, Vec3::Zero()),
                     std::vector<Vec3>(n_own, Vec3::Zero()),
                     std::vector<int>(n_own, 0),
                     {}};
  for (int sweep = 0; sweep < 16; ++sweep) {
    c.resize(n_own); // the copies of the last sweep go
    if (sweep > 0) refresh_changed(c, changed_own);
    if (moved_too_far(c, changed_own, nearby)) nearby = rebinned(c);
    if (g_.nranks_ > 1) {
      // Grains migrate after the step: one that flew out of its owner's slab is
      // met there by grains deeper inside their own slabs than one diameter.
      double outside = 0.0;
      for (std::size_t p = 0; p < n_own; ++p)
        outside = std::max(outside, g_.exchange_.outside_slab(g_.store_.z[p]));
      const double band = 1.0 + Comm(g_.comm_).max(outside);
      const std::vector<Candidate> ghosts = copies_near_faces(c, band);
      c.insert(c.end(), ghosts.begin(), ghosts.end());
    }
    auto pairs = overlapping_pairs(c, n_own, nearby, box);
    const long long found = Comm(g_.comm_).sum(static_cast<long long>(pairs.size()));
    if (found == 0) break;
    std::sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) {
      return std::minmax(c[a.first].id, c[a.second].id) <
             std::minmax(c[b.first].id, c[b.second].id);
    });
    overlap_pushes(c, pairs, box, sums);
    apply_overlap_pushes(sums, changed_own);
  }
}

void GrainCollisions::refresh_changed(std::vector<Candidate>& c,
                                      const std::vector<char>& changed_own) const {
  for (std::size_t p = 0; p < changed_own.size(); ++p) {
    c[p].changed = changed_own[p] != 0;
    if (!c[p].changed) continue;
    c[p].x0 = g_.store_.position(p);
    c[p].u = g_.store_.velocity(p);
    c[p].spin = g_.store_.spin(p);
  }
}

bool GrainCollisions::moved_too_far(const std::vector<Candidate>& c,
                                    const std::vector<char>& changed_own,
                                    const NearbyGrains& nearby) {
  const double allowed = nearby.allowance * nearby.allowance;
  for (std::size_t p = 0; p < changed_own.size(); ++p)
    if (changed_own[p] && (c[p].x0 - nearby.binned[p]).squaredNorm() > allowed) return true;
  return false;
}

GrainCollisions::NearbyGrains GrainCollisions::rebinned(const std::vector<Candidate>& own) const {
  // Within 1 + skin when listed, a pair can overlap only after one of its
  // grains has moved skin / 2.
  constexpr double kSkin = 0.5; // d
  NearbyGrains nearby{nullptr, {}, start_positions(own), 0.5 * kSkin};
  nearby.table = std::make_unique<CellTable>(nearby.binned, PeriodicBox{g_.setup_.lx, g_.setup_.lz},
                                             1.0 + kSkin);
  nearby.own_pairs = nearby.table->pairs();
  return nearby;
}

std::vector<std::pair<int, int>> GrainCollisions::overlapping_pairs(const std::vector<Candidate>& c,
                                                                    std::size_t n_own,
                                                                    const NearbyGrains& nearby,
                                                                    const PeriodicBox& box) {
  std::vector<std::pair<int, int>> pairs;
  auto overlapping = [&](int i, int j) {
    return (c[i].changed || c[j].changed) &&
           box.minimum_image(c[j].x0 - c[i].x0).squaredNorm() < 1.0;
  };
  for (const auto& [i, j] : nearby.own_pairs)
    if (overlapping(i, j)) pairs.emplace_back(i, j);
  std::vector<int> near;
  const int own = static_cast<int>(n_own);
  for (int q = own; q < static_cast<int>(c.size()); ++q) {
    near.clear();
    nearby.table->near(c[q].x0, near);
    for (const int p : near)
      if (p < own && overlapping(p, q)) pairs.emplace_back(p, q);
  }
  return pairs;
}

void GrainCollisions::overlap_pushes(const std::vector<Candidate>& c,
                                     const std::vector<std::pair<int, int>>& pairs,
                                     const PeriodicBox& box, OverlapPushes& sums) const {
  const ParticleParams& P = g_.setup_.params;
  const std::size_t n_own = g_.store_.size();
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
    if (approaching) binary_collision(si, sj, n, P.impact_restitution(), P.friction);
    for (auto [q, s, move] :
         {std::tuple{i, si, Vec3(-share_i * push)}, std::tuple{j, sj, Vec3(share_j * push)}}) {
      if (q >= static_cast<int>(n_own)) continue;
      sums.touched.push_back(static_cast<std::size_t>(q));
      sums.dx[q] += move;
      sums.du[q] += s.velocity - c[q].u;
      sums.dw[q] += s.spin - c[q].spin;
      sums.hits[q] += approaching;
    }
  }
}

void GrainCollisions::apply_overlap_pushes(OverlapPushes& sums, std::vector<char>& changed_own) {
  std::fill(changed_own.begin(), changed_own.end(), 0);
  std::sort(sums.touched.begin(), sums.touched.end());
  sums.touched.erase(std::unique(sums.touched.begin(), sums.touched.end()), sums.touched.end());
  for (const std::size_t p : sums.touched) {
    if (!sums.dx[p].isZero(0.0) || sums.hits[p] != 0) {
      Vec3 x = g_.store_.position(p) + sums.dx[p];
      x.y() = std::max(x.y(), kContactLevel);
      changed_own[p] = x != g_.store_.position(p) || sums.hits[p] != 0;
      g_.store_.set_position(p, x);
      g_.store_.set_velocity(p, g_.store_.velocity(p) + sums.du[p]);
      g_.store_.set_spin(p, g_.store_.spin(p) + sums.dw[p]);
      g_.store_.collisions[p] += sums.hits[p];
      g_.counters_.particle_collisions += sums.hits[p];
    }
    sums.dx[p].setZero(), sums.du[p].setZero(), sums.dw[p].setZero();
    sums.hits[p] = 0;
  }
  sums.touched.clear();
}

} // namespace salto
