#include "particles/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

namespace {

using Pairs = std::vector<std::pair<int, int>>;

// Cell rows a search keeps at least (grains within 64 cut-offs of the lowest
// have rows of their own: every saltation height).
constexpr double kMinRows = 64.0;

// The grains binned in cells of at least the cut-off, periodic in x and z,
// counting-sorted by cell so that each cell's grains lie together.
struct CellGrid {
  int ncx, ncy, ncz;
  double cx, cz, y_min, cutoff;
  PeriodicBox box;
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
    const double zw = p.z() - box.lz * std::floor(p.z() / box.lz);
    ix = std::min(ncx - 1, static_cast<int>(xw / cx));
    iz = std::min(ncz - 1, static_cast<int>(zw / cz));
    iy = static_cast<int>(std::min<double>(ncy - 1, (p.y() - y_min) / cutoff));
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
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int jy = iy + dy;
        if (jy < 0 || jy >= ncy) continue;
        for_each_in_row(ix - 1, ix + 1, jy, wrap(iz + dz, ncz), visit);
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

// The test of a pair, with the box and the cut-off by value so they stay in registers.
struct CloseEnough {
  PeriodicBox periods;
  double c2;
  bool operator()(const Vec3& a, const Vec3& b) const {
    return periods.minimum_image(b - a).squaredNorm() < c2;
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
        const int jz = CellGrid::wrap(iz + 1, g.ncz);
        for (int jy = std::max(0, iy - 1); jy <= std::min(g.ncy - 1, iy + 1); ++jy)
          g.for_each_in_row(ix - 1, ix + 1, jy, jz, with_cell);
      }
  return pairs;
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
  int ncz = std::max(1, static_cast<int>(box.lz / cutoff));
  // Rows of the cut-off's height up from the lowest grain; the last row holds
  // every grain above. Its grains are still binned in x and z, and the pair
  // test is on distances, so the bound changes no pair: it keeps a grain far
  // above the rest from costing a table of empty cells (memory and time).
  const double rows_wanted = (y_max - y_min) / cutoff + 1.0;
  const double max_rows = std::max(
      kMinRows, 4.0 * n / std::max(1.0, std::floor(box.lx / cutoff) * std::floor(box.lz / cutoff)));
  const int ncy = std::max(1, static_cast<int>(std::min(rows_wanted, max_rows)));
  // A search from a few active particles would spend its time building a table
  // of mostly empty cells: there, cells grow in x and z until there are no more
  // of them than particles (still at least 3 a direction).
  if (few_active)
    while (static_cast<long long>(ncx) * ncy * ncz > n && ncx >= 6 && ncz >= 6)
      ncx /= 2, ncz /= 2;
  if (ncx < 3 || ncz < 3) return false;
  grid = CellGrid{ncx, ncy, ncz, box.lx / ncx, box.lz / ncz, y_min, cutoff, box, {}, {}, {}};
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
