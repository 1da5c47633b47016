#pragma once
// Neighbour pairs within a cut-off distance in O(N): particles are binned in
// cubic-ish cells no smaller than the cut-off, periodic in x and z (minimum
// image), bounded in y, and only the 27 neighbouring cells are searched.
#include <memory>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace salto {

struct PeriodicBox {
  double lx, lz; // periods in x and z (units of d)
  // rint (one instruction) rounds as round (a libm call) does but at exact
  // halves, where either image is half a period away.
  [[nodiscard]] Vec3 minimum_image(Vec3 r) const {
    r.x() -= lx * std::rint(r.x() / lx);
    r.z() -= lz * std::rint(r.z() / lz);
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
// Grains binned once, in cells no smaller than `reach`: the pairs within
// reach, and the grains within reach of any point. Overlap removal lists the
// pairs within 1 + skin once and keeps the table while no grain has moved
// skin / 2 from where it was binned: every pair that can come within 1 of
// each other is in the list, every grain within 1 of a point near the table.
class CellTable {
public:
  CellTable(const std::vector<Vec3>& positions, const PeriodicBox& box, double reach);
  ~CellTable();
  CellTable(const CellTable&) = delete;
  CellTable& operator=(const CellTable&) = delete;
  // Pairs (i < j) within reach of each other where they were binned.
  [[nodiscard]] std::vector<std::pair<int, int>> pairs() const;
  // The grains within reach of x (from where they were binned), appended to `out`.
  void near(const Vec3& x, std::vector<int>& out) const;

private:
  struct Grid;
  std::unique_ptr<Grid> grid_; // none for a box under three cells across
  std::vector<Vec3> positions_;
  PeriodicBox box_;
  double reach_;
};

// The same by checking every pair, for tests.
std::vector<std::pair<int, int>> neighbour_pairs_brute_force(const std::vector<Vec3>& positions,
                                                             const PeriodicBox& box, double cutoff);

} // namespace salto
