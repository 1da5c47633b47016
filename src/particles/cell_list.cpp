#include "particles/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

namespace {

using Pairs = std::vector<std::pair<int, int>>;

// The cells a search keeps at most per grain (its walk and its table are
// O(cells), its pair tests O(grains x grains a cell)).
constexpr double kCellsPerGrain = 4.0;

// The grains binned in cells of at least the cut-off, periodic in x and z,
// counting-sorted by cell so that each cell's grains lie together.
struct CellGrid {
  int ncx, ncy, ncz;
  double cx, cz, y_min, cutoff;
  PeriodicBox box;
  // z periodic over the box, or (grains on one arc of it, a rank's slab) cells
  // from z0 over the arc only, with a gap of three cut-offs or more beyond.
  bool periodic_z = true;
  double z0 = 0.0;
  std::vector<int> start;   // the first sorted grain of each cell, and one past the last
  std::vector<int> order;   // the grain at each place of the cell order
  std::vector<Vec3> sorted; // their positions, in that order

  // A neighbour's cell index, one cell at most outside [0, nc): no division.
  static int wrap(int i, int nc) { return i < 0 ? i + nc : (i >= nc ? i - nc : i); }
  [[nodiscard]] std::size_t flat(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * ncy + iy) * ncx + ix;
  }
  void cell_of(const Vec3& p, int& ix, int& iy, int& iz) const {
    const double xw = p.x() - box.lx * std::floor(p.x() / box.lx);
    ix = std::min(ncx - 1, static_cast<int>(xw / cx));
    iz = z_cell(p.z());
    iy = static_cast<int>(std::min<double>(ncy - 1, (p.y() - y_min) / cutoff));
  }
  // On an arc, a point in the gap gets a cell beyond the nearer end of it
  // (ncz or more, -1 or less): within a cut-off of the arc means next to it.
  [[nodiscard]] int z_cell(double z) const {
    if (periodic_z) {
      const double zw = z - box.lz * std::floor(z / box.lz);
      return std::min(ncz - 1, static_cast<int>(zw / cz));
    }
    const double d = z - z0 - box.lz * std::floor((z - z0) / box.lz); // [0, lz) past z0
    const double past_end = d - ncz * cz;
    if (past_end < 0.0) return std::min(ncz - 1, static_cast<int>(d / cz));
    if (past_end < box.lz - d) return ncz + static_cast<int>(past_end / cz);
    return -1 - static_cast<int>((box.lz - d) / cz);
  }
  // The neighbouring plane iz + dz, or -1 past an arc's ends.
  [[nodiscard]] int z_neighbour(int iz, int dz) const {
    if (periodic_z) return wrap(iz + dz, ncz);
    return iz + dz >= 0 && iz + dz < ncz ? iz + dz : -1;
  }
  // The grains of cells lo..hi (each at most one outside [0, ncx)) of the
  // x-row (iy, iz): one contiguous stretch of the cell order unless the row
  // wraps there, which saves most of the short loops over single cells.
  template <class Visit> void for_each_in_row(int lo, int hi, int iy, int iz, Visit&& visit) const {
    auto stretch = [&](int from, int to) { // cells from..to, inside the row
      for (int b = start[flat(from, iy, iz)], e = start[flat(to, iy, iz) + 1]; b < e; ++b)
        visit(b);
    };
    if (lo >= 0 && hi < ncx) return stretch(lo, hi);
    for (int jx = lo; jx <= hi; ++jx)
      stretch(wrap(jx, ncx), wrap(jx, ncx));
  }
  // The grains of the 27 cells around x's cell (its rows within the grid).
  template <class Visit> void for_each_around(const Vec3& x, Visit&& visit) const {
    int ix, iy, iz;
    cell_of(x, ix, iy, iz);
    for (int dz = -1; dz <= 1; ++dz) {
      const int jz = z_neighbour(iz, dz);
      if (jz < 0) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int jy = iy + dy;
        if (jy < 0 || jy >= ncy) continue;
        for_each_in_row(ix - 1, ix + 1, jy, jz, visit);
      }
    }
  }
};

// Sorts the grains into the grid's cells (its sizes already set).
void fill_cells(CellGrid& g, const std::vector<Vec3>& positions) {
  const int n = static_cast<int>(positions.size());
  const std::size_t ncells = static_cast<std::size_t>(g.ncx) * g.ncy * g.ncz;
  g.start.assign(ncells + 1, 0);
  g.order.resize(n);
  std::vector<int> cell(n);
  for (int i = 0; i < n; ++i) {
    int ix, iy, iz;
    g.cell_of(positions[i], ix, iy, iz);
    cell[i] = static_cast<int>(g.flat(ix, iy, iz));
    ++g.start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c)
    g.start[c + 1] += g.start[c];
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (int i = 0; i < n; ++i)
    g.order[fill[cell[i]]++] = i;
  // Cell-ordered copies of the positions, so the pair loops read them in sequence.
  g.sorted.resize(n);
  for (int b = 0; b < n; ++b)
    g.sorted[b] = positions[g.order[b]];
}

// The test of a pair, with the periods and the cut-off by value so they stay
// in registers. The periods' inverses spare two divisions a test: the image
// taken changes only for a separation within an ulp of half a period, where
// both images lie half a period away (beyond the cut-off where the period is
// three cells or more).
struct CloseEnough {
  double lx, lz, inv_lx, inv_lz, c2;
  CloseEnough(const PeriodicBox& box, double cutoff2)
      : lx(box.lx), lz(box.lz), inv_lx(1.0 / box.lx), inv_lz(1.0 / box.lz), c2(cutoff2) {}
  bool operator()(const Vec3& a, const Vec3& b) const {
    Vec3 r = b - a;
    r.x() -= lx * std::rint(r.x() * inv_lx);
    r.z() -= lz * std::rint(r.z() * inv_lz);
    return r.squaredNorm() < c2;
  }
};

void keep(Pairs& pairs, int i, int j) {
  pairs.emplace_back(std::min(i, j), std::max(i, j));
}

// From each active grain, the 27 cells around it; a pair of two active ones is
// taken from the lower index only.
Pairs pairs_around_active(const CellGrid& g, const std::vector<Vec3>& positions,
                          const std::vector<char>& active) {
  Pairs pairs;
  const CloseEnough close{g.box, g.cutoff * g.cutoff};
  for (int i = 0; i < static_cast<int>(positions.size()); ++i) {
    if (!active[i]) continue;
    const Vec3 pi = positions[i];
    g.for_each_around(pi, [&](int b2) {
      const int j = g.order[b2];
      if (j == i || (active[j] && j < i)) return;
      if (close(pi, g.sorted[b2])) keep(pairs, i, j);
    });
  }
  return pairs;
}

// Each pair of cells once: a cell with itself, and with the 13 neighbours of
// the forward half-shell (periodic in x and z, at least 3 cells there, so the
// 26 neighbours are distinct and a cell never meets another twice).
Pairs pairs_in_half_shells(const CellGrid& g) {
  Pairs pairs;
  const CloseEnough close{g.box, g.cutoff * g.cutoff};
  for (int iz = 0; iz < g.ncz; ++iz)
    for (int iy = 0; iy < g.ncy; ++iy)
      for (int ix = 0; ix < g.ncx; ++ix) {
        const std::size_t c = g.flat(ix, iy, iz);
        const int c_begin = g.start[c], c_end = g.start[c + 1];
        if (c_begin == c_end) continue;
        for (int a = c_begin; a < c_end; ++a) {
          const Vec3 pa = g.sorted[a];
          for (int b2 = a + 1; b2 < c_end; ++b2)
            if (close(pa, g.sorted[b2])) keep(pairs, g.order[a], g.order[b2]);
        }
        // The half-shell as x-rows: the next cell of this row, the row above
        // (three cells), the three rows of the next z-plane (three cells each).
        auto with_cell = [&](int b2) {
          const Vec3 pb = g.sorted[b2];
          for (int a = c_begin; a < c_end; ++a)
            if (close(g.sorted[a], pb)) keep(pairs, g.order[a], g.order[b2]);
        };
        g.for_each_in_row(ix + 1, ix + 1, iy, iz, with_cell);
        if (iy + 1 < g.ncy) g.for_each_in_row(ix - 1, ix + 1, iy + 1, iz, with_cell);
        const int jz = g.z_neighbour(iz, 1);
        if (jz < 0) continue;
        for (int jy = std::max(0, iy - 1); jy <= std::min(g.ncy - 1, iy + 1); ++jy)
          g.for_each_in_row(ix - 1, ix + 1, jy, jz, with_cell);
      }
  return pairs;
}

// Where the grains lie in z: the box's bins of at least the cut-off, and,
// where a run of them is empty (a rank's grains and its neighbours' copies
// fill its slab and a band), the arc of bins from z0 that holds them all.
struct ZArc {
  bool periodic = true;
  int box_bins = 1, bins = 1; // the box's, the arc's
  double bin = 0.0, z0 = 0.0;
};

ZArc occupied_arc(const std::vector<Vec3>& positions, double lz, double cutoff) {
  ZArc arc;
  const int nb = std::max(1, static_cast<int>(lz / cutoff));
  arc.box_bins = arc.bins = nb;
  arc.bin = lz / nb;
  std::vector<char> used(static_cast<std::size_t>(nb), 0);
  for (const auto& p : positions) {
    const double zw = p.z() - lz * std::floor(p.z() / lz);
    used[static_cast<std::size_t>(std::min(nb - 1, static_cast<int>(zw / arc.bin)))] = 1;
  }
  // The longest circular run of empty bins: the arc starts after it.
  int best = 0, best_end = 0, run = 0;
  for (int b = 0; b < 2 * nb; ++b) {
    run = used[static_cast<std::size_t>(b % nb)] ? 0 : std::min(run + 1, nb);
    if (run > best) best = run, best_end = b % nb;
  }
  // A gap of three bins or more: a point in it is within a cut-off of one
  // end of the arc at most.
  if (best < 3 || best == nb) return arc;
  arc.periodic = false;
  const int first = (best_end + 1) % nb;
  arc.bins = nb - best;
  arc.z0 = first * arc.bin;
  return arc;
}

// The grid for a search within `cutoff`, sized as neighbour_pairs explains;
// false where the box is under three cells across (a search checks every pair).
bool size_grid(const std::vector<Vec3>& positions, const PeriodicBox& box, double cutoff,
               bool few_active, CellGrid& grid) {
  const int n = static_cast<int>(positions.size());
  double y_min = positions[0].y(), y_max = y_min;
  for (const auto& p : positions)
    y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
  // At least 3 cells per periodic direction so the 27 neighbours are distinct.
  int ncx = std::max(1, static_cast<int>(box.lx / cutoff));
  const ZArc arc = occupied_arc(positions, box.lz, cutoff);
  // A search walks every cell and the table holds them all: grains far
  // sparser than the cut-off's cells (a saltating layer has a grain in tens
  // of columns) would spend it on empty cells. So the cells grow in x and z
  // until there are at most kCellsPerGrain columns a grain (one a grain for a
  // search from a few active ones), still at least 3 a periodic direction.
  const double cells_wanted = (few_active ? 1.0 : kCellsPerGrain) * n;
  int merge = 1; // z bins a cell
  auto planes = [&] { return (arc.bins + merge - 1) / merge; };
  while (static_cast<double>(ncx) * planes() > cells_wanted && ncx >= 6 &&
         planes() >= (arc.periodic ? 6 : 2))
    ncx /= 2, merge *= 2;
  // Merged cells may reach into the gap: three bins of it stay clear, or the
  // box is taken whole.
  const bool periodic_z = arc.periodic || planes() * merge + 3 > arc.box_bins;
  const int ncz = periodic_z ? arc.box_bins / merge : planes();
  // Rows of the cut-off's height up from the lowest grain, as many as the
  // same budget allows; the last row holds every grain above. Its grains are
  // still binned in x and z, and the pair test is on distances, so neither
  // bound changes a pair: they bound the table, not what it finds.
  const double rows_wanted = (y_max - y_min) / cutoff + 1.0;
  const double max_rows = std::max(1.0, cells_wanted / (static_cast<double>(ncx) * ncz));
  const int ncy = std::max(1, static_cast<int>(std::min(rows_wanted, max_rows)));
  if (ncx < 3 || (periodic_z && ncz < 3)) return false;
  const double cz = periodic_z ? box.lz / ncz : arc.bin * merge;
  grid = CellGrid{.ncx = ncx,
                  .ncy = ncy,
                  .ncz = ncz,
                  .cx = box.lx / ncx,
                  .cz = cz,
                  .y_min = y_min,
                  .cutoff = cutoff,
                  .box = box,
                  .periodic_z = periodic_z,
                  .z0 = periodic_z ? 0.0 : arc.z0,
                  .start = {},
                  .order = {},
                  .sorted = {}};
  fill_cells(grid, positions);
  return true;
}

} // namespace

std::vector<std::pair<int, int>> neighbour_pairs(const std::vector<Vec3>& positions,
                                                 const PeriodicBox& box, double cutoff,
                                                 const std::vector<char>* active) {
  if (positions.size() < 2) return {};
  // Every particle active is the full search, which takes each pair of cells once.
  if (active && std::find(active->begin(), active->end(), 0) == active->end()) active = nullptr;
  CellGrid grid;
  if (!size_grid(positions, box, cutoff, active != nullptr, grid)) {
    auto all = neighbour_pairs_brute_force(positions, box, cutoff);
    if (active)
      std::erase_if(all,
                    [&](const auto& q) { return !(*active)[q.first] && !(*active)[q.second]; });
    return all;
  }
  return active ? pairs_around_active(grid, positions, *active) : pairs_in_half_shells(grid);
}

struct CellTable::Grid : CellGrid {};

CellTable::CellTable(const std::vector<Vec3>& positions, const PeriodicBox& box, double reach)
    : positions_(positions), box_(box), reach_(reach) {
  auto grid = std::make_unique<Grid>();
  if (positions.size() >= 2 && size_grid(positions, box, reach, false, *grid))
    grid_ = std::move(grid);
}

CellTable::~CellTable() = default;

std::vector<std::pair<int, int>> CellTable::pairs() const {
  if (positions_.size() < 2) return {};
  return grid_ ? pairs_in_half_shells(*grid_)
               : neighbour_pairs_brute_force(positions_, box_, reach_);
}

void CellTable::near(const Vec3& x, std::vector<int>& out) const {
  const CloseEnough close{box_, reach_ * reach_};
  if (!grid_) {
    for (int j = 0; j < static_cast<int>(positions_.size()); ++j)
      if (close(x, positions_[static_cast<std::size_t>(j)])) out.push_back(j);
    return;
  }
  const CellGrid& g = *grid_;
  g.for_each_around(x, [&](int b) {
    if (close(x, g.sorted[static_cast<std::size_t>(b)])) out.push_back(g.order[b]);
  });
}

std::vector<std::pair<int, int>> neighbour_pairs_brute_force(const std::vector<Vec3>& positions,
                                                             const PeriodicBox& box,
                                                             double cutoff) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(positions.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (box.minimum_image(positions[j] - positions[i]).squaredNorm() < cutoff * cutoff)
        pairs.emplace_back(i, j);
  return pairs;
}

} // namespace salto
