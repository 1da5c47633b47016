#pragma once
// Trilinear interpolation of the staggered channel fields at a point, in
// channel units (h = 1): each velocity component on its own faces, cell-centred
// fields at the centres, x periodic, z within the local slab and its ghost
// planes, y on the stretched grid (the wall ghosts carry the no-slip values, so
// u and w go linearly to zero at the wall).
#include <array>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "particles/vec3.hpp"

namespace salto {

enum class Staggering { UFace, VFace, WFace, Centre };

class StaggeredInterpolator {
public:
  explicit StaggeredInterpolator(const ChannelGrid& g) : g_(g) {}
  // Value of field f (staggered as `where`) at the channel point r; r.z must lie
  // in this rank's slab [k0 dz, (k0 + nz_local) dz).
  // `extra_planes`: ghost planes in z beyond the usual one (a field made with
  // nz_local + 2 extra_planes planes, plane k stored at k + extra_planes).
  [[nodiscard]] double value(const Field3& f, Staggering where, const Vec3& r,
                             int extra_planes = 0) const;
  // Cubic Lagrange interpolation on the 4 x 4 x 4 nodes around the point
  // (fourth order for smooth fields; non-uniform weights in y, the stencil
  // shifted inward at the walls). Needs two ghost planes in z (extra_planes = 1).
  [[nodiscard]] double cubic_value(const Field3& f, Staggering where, const Vec3& r,
                                   int extra_planes) const;
  [[nodiscard]] bool owns(double z) const;

  // The cell (i, j, k storage indices) whose 8 corners carry the point, and
  // the point's fractions along each edge: the weights of interpolation and,
  // for the two-way coupling, of projection back to the grid.
  struct Stencil {
    int i, j, k;
    double fx, fy, fz;
  };
  [[nodiscard]] Stencil locate(Staggering where, const Vec3& r, int extra_planes) const;
  // Trilinear value of f on a stencil found by locate() (reused across fields
  // of the same staggering and time levels).
  [[nodiscard]] static double value_at(const Field3& f, const Stencil& s);

private:
  const ChannelGrid& g_;
};

} // namespace salto
