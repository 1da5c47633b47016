#pragma once
// Grain-grain collisions of one step (physics-reference.md 4.2), over the
// grains of a ParticleSystem: contacts found on the straight paths of the
// step, taken in time order with one collision per grain, then overlaps left
// at the end of the step pushed apart. Every decision is ordered by grain
// ids, so 1 and N ranks agree bit for bit; grains near the slab faces take
// part through copies from the neighbours. It holds no state of its own.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "core/vec3.hpp"
#include "particles/cell_list.hpp"
#include "particles/hard_sphere_collision.hpp"

namespace salto {

class ParticleSystem;

class GrainCollisions {
public:
  explicit GrainCollisions(ParticleSystem& grains) : g_(grains) {}
  // The collisions of the step that took the grains from `start` to `end`
  // (their positions now), then the overlaps left pushed apart. Collective.
  void collide(const std::vector<Vec3>& start, const std::vector<Vec3>& end);
  // The deepest overlap of two grains (1 - their centres' distance) on this
  // rank, copies of the neighbours' included; 0 for none. Collective.
  [[nodiscard]] double deepest_overlap() const;

private:
  // What one grain of a collision takes: its new velocity and spin, the end of
  // its step x_end, a rebound where the collision drove it into the bed.
  void take_collision(std::size_t p, const SphereState& s, Vec3 x_end, bool approaching);
  // Own grains that may overlap: a table of them (copies too, where the
  // contact search made it), the pairs of own grains within its reach, and
  // how far (d) an own grain may move from where it was binned before the
  // pairs miss one within 1, or the table one within 1 of a copy.
  struct NearbyGrains {
    std::unique_ptr<CellTable> table;
    std::vector<std::pair<int, int>> own_pairs;
    std::vector<Vec3> binned;
    double allowance = 0.0;
  };
  void resolve_overlaps(NearbyGrains& nearby);
  // A grain in the collision search: its start, mean velocity over the step,
  // end-of-step velocity and spin (own grains first, then other ranks' copies).
  struct Candidate {
    Vec3 x0, xbar_velocity, u, spin;
    std::uint64_t id;
    bool changed = true; // by the last sweep of overlap removal
  };
  // This rank's grains at their current state (no path, all changed).
  [[nodiscard]] std::vector<Candidate> own_grains() const;
  // Those, then the copies of the neighbours' within `band` of the slab
  // faces (collective).
  [[nodiscard]] std::vector<Candidate> grains_with_copies(double band) const;
  [[nodiscard]] static std::vector<Vec3> start_positions(const std::vector<Candidate>& c);
  // A contact of two candidates at tau (d/u*) into the step; a < b by id.
  struct CollisionEvent {
    double tau;
    std::uint64_t id_a, id_b;
    int a, b;
  };
  // The contacts of the candidates' straight paths within the step h, in
  // time order with ties broken by ids.
  [[nodiscard]] static std::vector<CollisionEvent>
  contact_events(const std::vector<Candidate>& c, const std::vector<std::pair<int, int>>& pairs,
                 const PeriodicBox& box, double h);
  // One sweep of overlap removal, summed per own grain: displacement,
  // velocity and spin changes, and the collisions taken; `touched` lists the
  // grains with a sum (the rest stay zero from sweep to sweep).
  struct OverlapPushes {
    std::vector<Vec3> dx, du, dw;
    std::vector<int> hits;
    std::vector<std::size_t> touched;
  };
  // The pairs of a sweep: within 1 of each other now, one of them changed by
  // the last sweep; own pairs from the list, own grains with copies from the
  // table around each copy.
  [[nodiscard]] static std::vector<std::pair<int, int>>
  overlapping_pairs(const std::vector<Candidate>& c, std::size_t n_own, const NearbyGrains& nearby,
                    const PeriodicBox& box);
  [[nodiscard]] static bool moved_too_far(const std::vector<Candidate>& c,
                                          const std::vector<char>& changed_own,
                                          const NearbyGrains& nearby);
  // The own grains binned anew where they are.
  [[nodiscard]] NearbyGrains rebinned(const std::vector<Candidate>& own) const;
  void overlap_pushes(const std::vector<Candidate>& c,
                      const std::vector<std::pair<int, int>>& pairs, const PeriodicBox& box,
                      OverlapPushes& sums) const;
  // Applies a sweep's sums and clears them; changed_own marks the grains it
  // moved or struck (and only those).
  void apply_overlap_pushes(OverlapPushes& sums, std::vector<char>& changed_own);
  // The own candidates' states from the grains a sweep changed.
  void refresh_changed(std::vector<Candidate>& c, const std::vector<char>& changed_own) const;
  [[nodiscard]] std::vector<Candidate> copies_near_faces(const std::vector<Candidate>& own,
                                                         double band) const;

  ParticleSystem& g_;
};

} // namespace salto
