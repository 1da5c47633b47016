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
  // At least 3 cells per periodic direction so the 27 neighbours are distinct.
  const int ncx = std::max(1, static_cast<int>(box.lx / cutoff));
  const int ncz = std::max(1, static_cast<int>(box.lz / cutoff));
  const int ncy = std::max(1, static_cast<int>((y_max - y_min) / cutoff) + 1);
  if (ncx < 3 || ncz < 3) {
    auto all = neighbour_pairs_brute_force(positions, box, cutoff);
    if (active)
      std::erase_if(all,
                    [&](const auto& q) { return !(*active)[q.first] && !(*active)[q.second]; });
    return all;
  }
  const double cx = box.lx / ncx, cz = box.lz / ncz;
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
  const double c2 = cutoff * cutoff;
  auto test = [&](int i, int j) {
    if (box.minimum_image(positions[j] - positions[i]).squaredNorm() < c2)
      pairs.emplace_back(std::min(i, j), std::max(i, j));
  };
  if (active) {
    // From each active particle, the 27 cells around it; a pair of two
    // active ones is taken from the lower index only.
    for (int i = 0; i < n; ++i) {
      if (!(*active)[i]) continue;
      int ix, iy, iz;
      cell_of(positions[i], ix, iy, iz);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const int jy = iy + dy;
          if (jy < 0 || jy >= ncy) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const std::size_t d = flat((ix + dx + ncx) % ncx, jy, (iz + dz + ncz) % ncz);
            for (int b2 = start[d]; b2 < start[d + 1]; ++b2) {
              const int j = order[b2];
              if (j == i || ((*active)[j] && j < i)) continue;
              test(i, j);
            }
          }
        }
    }
    std::sort(pairs.begin(), pairs.end());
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
        for (int a = c_begin; a < c_end; ++a)
          for (int b2 = a + 1; b2 < c_end; ++b2)
            test(order[a], order[b2]);
        for (int dz = 0; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              if (dz == 0 && (dy < 0 || (dy == 0 && dx <= 0))) continue; // the other half
              const int jy = iy + dy;
              if (jy < 0 || jy >= ncy) continue;
              const int jx = (ix + dx + ncx) % ncx, jz = (iz + dz + ncz) % ncz;
              const std::size_t d = flat(jx, jy, jz);
              for (int a = c_begin; a < c_end; ++a)
                for (int b2 = start[d]; b2 < start[d + 1]; ++b2)
                  test(order[a], order[b2]);
            }
      }
  std::sort(pairs.begin(), pairs.end());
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
