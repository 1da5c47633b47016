#include "flow/pressure_multigrid.hpp"

#include <algorithm>
#include <cmath>

#include "core/halo.hpp"
#include "flow/wall_normal_stencil.hpp"

namespace salto {

namespace {
// The smallest of 2, 3, 5 that divides n (0 when none does or n is 1).
int coarsening_ratio(int n) {
  for (int r : {2, 3, 5})
    if (n > 1 && n % r == 0) return r;
  return 0;
}

// Every rank's z planes on a level: [start, start + size).
struct Ownership {
  std::vector<int> starts, sizes;
};

// A coarse level keeps the finer one's split divided by rz when that divides
// on every rank (the transfers then stay between neighbours); otherwise the
// planes are split evenly (some ranks may own none).
Ownership own_planes(const Ownership& finer, int rz, int nz, PressureLevel& lv, int rank) {
  const int nranks = static_cast<int>(finer.sizes.size());
  Ownership o{std::vector<int>(nranks), std::vector<int>(nranks)};
  lv.aligned = true;
  for (int r = 0; r < nranks; ++r)
    lv.aligned = lv.aligned && finer.starts[r] % rz == 0 && finer.sizes[r] % rz == 0;
  for (int r = 0; r < nranks; ++r) {
    if (lv.aligned) {
      o.starts[r] = finer.starts[r] / rz;
      o.sizes[r] = finer.sizes[r] / rz;
    } else {
      const int base = nz / nranks, extra = nz % nranks;
      o.sizes[r] = base + (r < extra ? 1 : 0);
      o.starts[r] = r * base + (r < extra ? r : extra);
    }
  }
  lv.k0 = o.starts[rank];
  lv.nz_local = o.sizes[rank];
  return o;
}

} // namespace

std::vector<PressureLevel> pressure_levels(const ChannelGrid& g, int min_columns) {
  std::vector<PressureLevel> levels(1);
  PressureLevel& fine = levels[0];
  fine.nx = g.nx;
  fine.nz = g.nz;
  fine.dx = g.dx;
  fine.dz = g.dz;
  fine.k0 = g.k0;
  fine.nz_local = g.nz_local;
  Ownership owned{g.slab_starts, g.slab_sizes};
  for (;;) {
    const PressureLevel& cur = levels.back();
    if (cur.nx * cur.nz <= min_columns) break;
    const int px = coarsening_ratio(cur.nx), pz = coarsening_ratio(cur.nz);
    // Coarsen the finer direction; both when they are within a factor 2,
    // which keeps the x-z cells near square and point smoothing in x-z good
    // (a factor 1.5 first coarsened the thesis grid in z alone: 7 % dearer).
    const bool cx = px > 0 && (cur.dx <= 2.0 * cur.dz || pz == 0);
    const bool cz = pz > 0 && (cur.dz <= 2.0 * cur.dx || px == 0);
    if (!cx && !cz) break;
    PressureLevel next;
    next.rx = cx ? px : 1;
    next.rz = cz ? pz : 1;
    next.nx = cur.nx / next.rx;
    next.nz = cur.nz / next.rz;
    next.dx = cur.dx * next.rx;
    next.dz = cur.dz * next.rz;
    owned = own_planes(owned, next.rz, next.nz, next, g.rank);
    levels.push_back(next);
  }
  return levels;
}

void exchange_neighbour_planes(const double* data, const PressureLevel& level, int ny,
                               MPI_Comm comm, double* below, double* above) {
  const int plane = level.nx * ny;
  const double* first = data;
  const double* last = data + static_cast<std::size_t>(level.nz_local - 1) * plane;
  // The first plane goes down and comes back from above as the up neighbour's
  // first; the last goes up and arrives below as the down neighbour's last.
  exchange_with_neighbours(first, last, above, below, plane, comm);
}

PetscHandle<Mat, MatDestroy>
assemble_pressure_operator(const ChannelGrid& g, const PressureLevel& lv, MPI_Comm comm, bool pin) {
  const PetscInt rows = static_cast<PetscInt>(lv.nx) * g.ny * lv.nz_local;
  const PetscInt total = static_cast<PetscInt>(lv.nx) * g.ny * lv.nz;
  PetscHandle<Mat, MatDestroy> a;
  // Up to 7 entries per row; only the z neighbours can belong to another rank.
  petsc_check(MatCreateAIJ(comm, rows, rows, total, total, 7, nullptr, 2, nullptr, a.out()),
              "MatCreateAIJ");
  const double dx2 = 1.0 / (lv.dx * lv.dx), dz2 = 1.0 / (lv.dz * lv.dz);
  for (int k = lv.k0; k < lv.k0 + lv.nz_local; ++k)
    for (int i = 0; i < lv.nx; ++i)
      for (int j = 0; j < g.ny; ++j) {
        const double vol = lv.dx * g.dyc(j) * lv.dz;
        const double south = j > 0 ? wall_normal::centre_south(g, j, 1.0) : 0.0;
        const double north = j < g.ny - 1 ? wall_normal::centre_north(g, j, 1.0) : 0.0;
        const PetscInt row = level_index(g, lv, i, j, k);
        PetscInt cols[7];
        PetscScalar vals[7];
        int n = 0;
        auto add = [&](int ci, int cj, int ck, double coefficient) {
          cols[n] = level_index(g, lv, (ci + lv.nx) % lv.nx, cj, (ck + lv.nz) % lv.nz);
          vals[n++] = -vol * coefficient;
        };
        // Neighbours that wrap onto the row itself (one or two cells across)
        // add up: ADD_VALUES makes those periodic couplings right.
        add(i, j, k, -2.0 * dx2 - 2.0 * dz2 - south - north);
        add(i - 1, j, k, dx2);
        add(i + 1, j, k, dx2);
        add(i, j, k - 1, dz2);
        add(i, j, k + 1, dz2);
        if (j > 0) add(i, j - 1, k, south);
        if (j < g.ny - 1) add(i, j + 1, k, north);
        if (pin && row == 0) n = 1; // cell 0: the diagonal only
        if (pin && row != 0)
          for (int q = 0; q < n; ++q)
            if (cols[q] == 0) vals[q] = 0.0;
        petsc_check(MatSetValues(a.get(), 1, &row, n, cols, vals, ADD_VALUES), "MatSetValues");
      }
  petsc_check(MatAssemblyBegin(a.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(a.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return a;
}

namespace {
struct Wrapped {
  int lo, hi;  // coarse cells, periodic
  double w_hi; // weight of hi; lo gets 1 - w_hi
};
// Without a second cell (ratio 1) hi is lo, so no zero entry is stored.
Wrapped wrapped(LinearWeights w, int n_coarse) {
  const int lo = (w.lo + n_coarse) % n_coarse;
  return {lo, w.w_hi > 0.0 ? (w.lo + 1) % n_coarse : lo, w.w_hi};
}
} // namespace

LinearWeights linear_weights(int f, int ratio) {
  if (ratio == 1) return {f, 0.0};
  // Fine cell f sits at (f + 0.5) / ratio - 0.5 in coarse cell units.
  const double s = (f + 0.5) / ratio - 0.5;
  const int lo = static_cast<int>(std::floor(s));
  return {lo, s - lo};
}

PetscHandle<Mat, MatDestroy> assemble_interpolation(const ChannelGrid& g, const PressureLevel& fine,
                                                    const PressureLevel& coarse, MPI_Comm comm) {
  const PetscInt rows = static_cast<PetscInt>(fine.nx) * g.ny * fine.nz_local;
  const PetscInt cols_local = static_cast<PetscInt>(coarse.nx) * g.ny * coarse.nz_local;
  const PetscInt rows_total = static_cast<PetscInt>(fine.nx) * g.ny * fine.nz;
  const PetscInt cols_total = static_cast<PetscInt>(coarse.nx) * g.ny * coarse.nz;
  PetscHandle<Mat, MatDestroy> p;
  petsc_check(
      MatCreateAIJ(comm, rows, cols_local, rows_total, cols_total, 4, nullptr, 4, nullptr, p.out()),
      "MatCreateAIJ");
  for (int k = fine.k0; k < fine.k0 + fine.nz_local; ++k) {
    const Wrapped wz = wrapped(linear_weights(k, coarse.rz), coarse.nz);
    for (int i = 0; i < fine.nx; ++i) {
      const Wrapped wx = wrapped(linear_weights(i, coarse.rx), coarse.nx);
      for (int j = 0; j < g.ny; ++j) {
        const PetscInt row = level_index(g, fine, i, j, k);
        const PetscInt cols[4] = {
            level_index(g, coarse, wx.lo, j, wz.lo), level_index(g, coarse, wx.hi, j, wz.lo),
            level_index(g, coarse, wx.lo, j, wz.hi), level_index(g, coarse, wx.hi, j, wz.hi)};
        const PetscScalar vals[4] = {(1.0 - wx.w_hi) * (1.0 - wz.w_hi), wx.w_hi * (1.0 - wz.w_hi),
                                     (1.0 - wx.w_hi) * wz.w_hi, wx.w_hi * wz.w_hi};
        petsc_check(MatSetValues(p.get(), 1, &row, 4, cols, vals, ADD_VALUES), "MatSetValues");
      }
    }
  }
  petsc_check(MatAssemblyBegin(p.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(p.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return p;
}

} // namespace salto
