#include "particles/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

std::vector<std::pair<int, int>> neighbour_pairs(const std::vector<Vec3>& positions,
                                                 const PeriodicBox& box, double cutoff,
                                                 const std::vector<char>* active) {
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(positions.size());
  if (n < 2) return pairs;
  double y_min = positions[0].y(), y_max = y_min;
  for (const auto& p : positions)
    y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
  // Every particle active is the full search, which takes each pair of cells once.
  if (active && std::find(active->begin(), active->end(), 0) == active->end()) active = nullptr;
  // At least 3 cells per periodic direction so the 27 neighbours are distinct.
  int ncx = std::max(1, static_cast<int>(box.lx / cutoff));
  int ncz = std::max(1, static_cast<int>(box.lz / cutoff));
  const int ncy = std::max(1, static_cast<int>((y_max - y_min) / cutoff) + 1);
  // A search from a few active particles would spend its time building a table
  // of mostly empty cells: there, cells grow in x and z until there are no more
  // of them than particles (still at least 3 a direction).
  if (active)
    while (static_cast<long long>(ncx) * ncy * ncz > n && ncx >= 6 && ncz >= 6)
      ncx /= 2, ncz /= 2;
  if (ncx < 3 || ncz < 3) {
    auto all = neighbour_pairs_brute_force(positions, box, cutoff);
    if (active)
      std::erase_if(all,
                    [&](const auto& q) { return !(*active)[q.first] && !(*active)[q.second]; });
    return all;
  }
  const double cx = box.lx / ncx, cz = box.lz / ncz;
  // A neighbour's cell index, one cell at most outside [0, nc): no division.
  auto wrap = [](int i, int nc) { return i < 0 ? i + nc : (i >= nc ? i - nc : i); };
  auto cell_of = [&](const Vec3& p, int& ix, int& iy, int& iz) {
    const double xw = p.x() - box.lx * std::floor(p.x() / box.lx);
    const double zw = p.z() - box.lz * std::floor(p.z() / box.lz);
    ix = std::min(ncx - 1, static_cast<int>(xw / cx));
    iz = std::min(ncz - 1, static_cast<int>(zw / cz));
    iy = std::min(ncy - 1, static_cast<int>((p.y() - y_min) / cutoff));
  };
  const std::size_t ncells = static_cast<std::size_t>(ncx) * ncy * ncz;
  auto flat = [&](int ix, int iy, int iz) {
    return (static_cast<std::size_t>(iz) * ncy + iy) * ncx + ix;
  };
  // Grains sorted by cell (counting sort): each cell's grains lie together.
  std::vector<int> start(ncells + 1, 0), cell(n), order(n);
  for (int i = 0; i < n; ++i) {
    int ix, iy, iz;
    cell_of(positions[i], ix, iy, iz);
    cell[i] = static_cast<int>(flat(ix, iy, iz));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c)
    start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i)
      order[fill[cell[i]]++] = i;
  }
  // The particles of cells lo..hi (each at most one outside [0, ncx)) of the
  // x-row (iy, iz): one contiguous stretch of the cell order unless the row
  // wraps there, which saves most of the short loops over single cells.
  auto for_each_in_row = [&](int lo, int hi, int iy, int iz, auto&& visit) {
    auto stretch = [&](int from, int to) { // cells from..to, inside the row
      for (int b = start[flat(from, iy, iz)], e = start[flat(to, iy, iz) + 1]; b < e; ++b)
        visit(b);
    };
    if (lo >= 0 && hi < ncx) return stretch(lo, hi);
    for (int jx = lo; jx <= hi; ++jx)
      stretch(wrap(jx, ncx), wrap(jx, ncx));
  };
  // Cell-ordered copies of the positions, so the pair loops read them in
  // sequence; the box and the cut-off by value, so they stay in registers.
  std::vector<Vec3> sorted(n);
  for (int b = 0; b < n; ++b)
    sorted[b] = positions[order[b]];
  const double c2 = cutoff * cutoff;
  const PeriodicBox periods = box;
  auto close = [periods, c2](const Vec3& a, const Vec3& b) {
    return periods.minimum_image(b - a).squaredNorm() < c2;
  };
  auto keep = [&pairs](int i, int j) { pairs.emplace_back(std::min(i, j), std::max(i, j)); };
  if (active) {
    // From each active particle, the 27 cells around it; a pair of two
    // active ones is taken from the lower index only.
    for (int i = 0; i < n; ++i) {
      if (!(*active)[i]) continue;
      const Vec3 pi = positions[i];
      int ix, iy, iz;
      cell_of(pi, ix, iy, iz);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const int jy = iy + dy;
          if (jy < 0 || jy >= ncy) continue;
          for_each_in_row(ix - 1, ix + 1, jy, wrap(iz + dz, ncz), [&](int b2) {
            const int j = order[b2];
            if (j == i || ((*active)[j] && j < i)) return;
            if (close(pi, sorted[b2])) keep(i, j);
          });
        }
    }
    return pairs;
  }
  // Each pair of cells once: a cell with itself, and with the 13 neighbours
  // of the forward half-shell (periodic in x and z, at least 3 cells there, so
  // the 26 neighbours are distinct and a cell never meets another twice).
  for (int iz = 0; iz < ncz; ++iz)
    for (int iy = 0; iy < ncy; ++iy)
      for (int ix = 0; ix < ncx; ++ix) {
        const std::size_t c = flat(ix, iy, iz);
        const int c_begin = start[c], c_end = start[c + 1];
        if (c_begin == c_end) continue;
        for (int a = c_begin; a < c_end; ++a) {
          const Vec3 pa = sorted[a];
          for (int b2 = a + 1; b2 < c_end; ++b2)
            if (close(pa, sorted[b2])) keep(order[a], order[b2]);
        }
        // The half-shell as x-rows: the next cell of this row, the row above
        // (three cells), the three rows of the next z-plane (three cells each).
        auto with_cell = [&](int b2) {
          const Vec3 pb = sorted[b2];
          for (int a = c_begin; a < c_end; ++a)
            if (close(sorted[a], pb)) keep(order[a], order[b2]);
        };
        for_each_in_row(ix + 1, ix + 1, iy, iz, with_cell);
        if (iy + 1 < ncy) for_each_in_row(ix - 1, ix + 1, iy + 1, iz, with_cell);
        const int jz = wrap(iz + 1, ncz);
        for (int jy = std::max(0, iy - 1); jy <= std::min(ncy - 1, iy + 1); ++jy)
          for_each_in_row(ix - 1, ix + 1, jy, jz, with_cell);
      }
  return pairs;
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
