#include "particles/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

std::vector<std::pair<int, int>> neighbour_pairs(const std::vector<Vec3>& positions,
                                                 const PeriodicBox& box, double cutoff) {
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
  if (ncx < 3 || ncz < 3) return neighbour_pairs_brute_force(positions, box, cutoff);
  const double cx = box.lx / ncx, cz = box.lz / ncz;
  auto cell_of = [&](const Vec3& p, int& ix, int& iy, int& iz) {
    const double xw = p.x() - box.lx * std::floor(p.x() / box.lx);
    const double zw = p.z() - box.lz * std::floor(p.z() / box.lz);
    ix = std::min(ncx - 1, static_cast<int>(xw / cx));
    iz = std::min(ncz - 1, static_cast<int>(zw / cz));
    iy = std::min(ncy - 1, static_cast<int>((p.y() - y_min) / cutoff));
  };
  const std::size_t ncells = static_cast<std::size_t>(ncx) * ncy * ncz;
  std::vector<int> head(ncells, -1), next(n, -1);
  auto flat = [&](int ix, int iy, int iz) {
    return (static_cast<std::size_t>(iz) * ncy + iy) * ncx + ix;
  };
  for (int i = 0; i < n; ++i) {
    int ix, iy, iz;
    cell_of(positions[i], ix, iy, iz);
    const std::size_t c = flat(ix, iy, iz);
    next[i] = head[c];
    head[c] = i;
  }
  const double c2 = cutoff * cutoff;
  for (int i = 0; i < n; ++i) {
    int ix, iy, iz;
    cell_of(positions[i], ix, iy, iz);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int jy = iy + dy;
        if (jy < 0 || jy >= ncy) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int jx = (ix + dx + ncx) % ncx, jz = (iz + dz + ncz) % ncz;
          for (int j = head[flat(jx, jy, jz)]; j >= 0; j = next[j]) {
            if (j <= i) continue;
            if (box.minimum_image(positions[j] - positions[i]).squaredNorm() < c2)
              pairs.emplace_back(i, j);
          }
        }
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
