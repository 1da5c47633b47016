#pragma once
// Trilinear interpolation of the staggered channel fields at a point, in
// channel units (h = 1): each velocity component on its own faces, cell-centred
// fields at the centres, x periodic, z within the local slab and its ghost
// planes, y on the stretched grid (the wall ghosts carry the no-slip values, so
// u and w go linearly to zero at the wall).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "core/vec3.hpp"

namespace salto {

enum class Staggering { UFace, VFace, WFace, Centre };

class StaggeredInterpolator {
public:
  explicit StaggeredInterpolator(const ChannelGrid& g);
  // Value of field f (staggered as `where`) at the channel point r; r.z must lie
  // in this rank's slab [k0 dz, (k0 + nz_local) dz), or within f's extra ghost
  // planes of it.
  [[nodiscard]] double value(const Field3& f, Staggering where, const Vec3& r) const;
  // Cubic Lagrange interpolation on the 4 x 4 x 4 nodes around the point
  // (fourth order for smooth fields; non-uniform weights in y, the stencil
  // shifted inward at the walls). Needs two ghost planes in z.
  [[nodiscard]] double cubic_value(const FieldView& f, Staggering where, const Vec3& r) const;
  [[nodiscard]] double cubic_value(const Field3& f, Staggering where, const Vec3& r) const {
    return cubic_value(f.view(), where, r);
  }
  [[nodiscard]] bool owns(double z) const;

  // The cell (i, j, k: its lowest corner) whose 8 corners carry the point,
  // and the point's fractions along each edge: the weights of interpolation
  // and, for the two-way coupling, of projection back to the grid. The cell
  // stays within `ghosts_z` planes of the slab.
  struct Stencil {
    int i, j, k;
    double fx, fy, fz;
  };
  [[nodiscard]] Stencil locate(Staggering where, const Vec3& r, int ghosts_z) const;
  // Trilinear value of f on a stencil found by locate() (reused across fields
  // of the same staggering and time levels).
  [[nodiscard]] static double value_at(const FieldView& f, const Stencil& s) {
    const double* p = f.origin + s.i * f.sx + s.j * f.sy + s.k * f.sz;
    auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
    const std::ptrdiff_t x = f.sx, y = f.sy, z = f.sz;
    const double c00 = lerp(p[0], p[x], s.fx), c10 = lerp(p[y], p[y + x], s.fx);
    const double c01 = lerp(p[z], p[z + x], s.fx), c11 = lerp(p[y + z], p[y + z + x], s.fx);
    return lerp(lerp(c00, c10, s.fy), lerp(c01, c11, s.fy), s.fz);
  }
  [[nodiscard]] static double value_at(const Field3& f, const Stencil& s) {
    return value_at(f.view(), s);
  }

  // One axis of a stencil: the lower node and the fraction towards the next.
  struct Stop {
    int n;
    double f;
  };
  // y of the channel point (clamped to the walls) on the face rows (v) or on
  // the centre rows with their wall ghosts (everything else).
  [[nodiscard]] Stop y_stop(double y, bool face) const;
  // x on the faces (u) or the centres; z on the faces (w) or the centres, as a
  // local plane index, clamped to `ghosts_z` planes of the slab.
  [[nodiscard]] Stop x_stop(double x, bool face) const;
  [[nodiscard]] Stop z_stop(double z, bool face, int ghosts_z) const;
  // x wrapped into [0, lx), z moved to its periodic image nearest the slab.
  [[nodiscard]] double wrap_x(double x) const;
  [[nodiscard]] double near_slab_z(double z) const;

private:
  const ChannelGrid& g_;
  // y -> the row whose interval holds it, from a table of uniform bins no
  // wider than the finest cell (one step of correction at most): a stretched
  // grid's binary search costs more than the whole trilinear read.
  double bins_per_y_ = 1.0;
  std::vector<int> face_row_of_bin_, centre_row_of_bin_;
  // 1 / (y_face[j + 1] - y_face[j]), j = 0..ny-1; 1 / (y_c(j + 1) - y_c(j)), j = -1..ny-1 at [j +
  // 1].
  std::vector<double> inv_face_gap_, inv_centre_gap_;
  double inv_dx_ = 1.0, inv_dz_ = 1.0;
};

// Inline: a grain reads these a dozen times per step.
inline StaggeredInterpolator::Stop StaggeredInterpolator::y_stop(double y, bool face) const {
  y = std::clamp(y, 0.0, 2.0);
  const auto b = std::min(static_cast<std::size_t>(y * bins_per_y_), face_row_of_bin_.size() - 1);
  if (face) {
    // faces y_face[0..ny]: the row j with y_face[j] <= y < y_face[j + 1].
    const double* yf = g_.y_face.data();
    int j = face_row_of_bin_[b];
    while (j < g_.ny - 1 && y >= yf[j + 1])
      ++j;
    while (j > 0 && y < yf[j]) // a bin edge rounded past a face
      --j;
    return {j, (y - yf[j]) * inv_face_gap_[static_cast<std::size_t>(j)]};
  }
  // centres y_c(-1..ny) at [j + 1], the ghosts mirrored about the walls.
  const double* yc = g_.y_centre_.data() + 1;
  int j = centre_row_of_bin_[b];
  while (j < g_.ny - 1 && y >= yc[j + 1])
    ++j;
  while (j > -1 && y < yc[j])
    --j;
  return {j, (y - yc[j]) * inv_centre_gap_[static_cast<std::size_t>(j + 1)]};
}

inline double StaggeredInterpolator::wrap_x(double x) const {
  return x - g_.lx * std::floor(x / g_.lx);
}

inline double StaggeredInterpolator::near_slab_z(double z) const {
  // A predicted position may sit just across the periodic seam.
  const double z_mid = (g_.k0 + 0.5 * g_.nz_local) * g_.dz;
  return z - g_.lz * std::floor((z - z_mid) / g_.lz + 0.5);
}

inline StaggeredInterpolator::Stop StaggeredInterpolator::x_stop(double x, bool face) const {
  // Faces at i dx, centres at (i + 1/2) dx; the ghost i = -1 and i = nx are periodic copies.
  const double xs = face ? x * inv_dx_ : x * inv_dx_ - 0.5;
  const int i = std::clamp(static_cast<int>(std::floor(xs)), -1, g_.nx - 1);
  return {i, xs - i};
}

inline StaggeredInterpolator::Stop StaggeredInterpolator::z_stop(double z, bool face,
                                                                 int ghosts_z) const {
  const int extra_planes = ghosts_z - 1; // beyond the one every field has
  const double zs = (face ? z * inv_dz_ : z * inv_dz_ - 0.5) - g_.k0;
  const int k = std::clamp(static_cast<int>(std::floor(zs)), -1 - extra_planes,
                           g_.nz_local - 1 + extra_planes);
  return {k, zs - k};
}

} // namespace salto
