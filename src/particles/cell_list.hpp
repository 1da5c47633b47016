#pragma once
// Neighbour pairs within a cut-off distance in O(N): particles are binned in
// cubic-ish cells no smaller than the cut-off, periodic in x and z (minimum
// image), bounded in y, and only the 27 neighbouring cells are searched.
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace salto {

struct PeriodicBox {
  double lx, lz; // periods in x and z (units of d)
  [[nodiscard]] Vec3 minimum_image(Vec3 r) const {
    r.x() -= lx * std::round(r.x() / lx);
    r.z() -= lz * std::round(r.z() / lz);
    return r;
  }
};

// Pairs (i < j), in no particular order, whose minimum-image distance is
// below `cutoff`; with `active`, only the pairs with at least one active
// particle (a later sweep of overlap removal needs only the pairs whose state
// changed).
std::vector<std::pair<int, int>> neighbour_pairs(const std::vector<Vec3>& positions,
                                                 const PeriodicBox& box, double cutoff,
                                                 const std::vector<char>* active = nullptr);
// The same by checking every pair, for tests.
std::vector<std::pair<int, int>> neighbour_pairs_brute_force(const std::vector<Vec3>& positions,
                                                             const PeriodicBox& box, double cutoff);

} // namespace salto
