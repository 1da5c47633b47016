#pragma once
// Trilinear interpolation of the staggered channel fields at a point, in
// channel units (h = 1): each velocity component on its own faces, cell-centred
// fields at the centres, x periodic, z within the local slab and its ghost
// planes, y on the stretched grid (the wall ghosts carry the no-slip values, so
// u and w go linearly to zero at the wall).
#include <array>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "core/vec3.hpp"

namespace salto {

enum class Staggering { UFace, VFace, WFace, Centre };

class StaggeredInterpolator {
public:
  explicit StaggeredInterpolator(const ChannelGrid& g) : g_(g) {}
  // Value of field f (staggered as `where`) at the channel point r; r.z must lie
  // in this rank's slab [k0 dz, (k0 + nz_local) dz), or within f's extra ghost
  // planes of it.
  [[nodiscard]] double value(const Field3& f, Staggering where, const Vec3& r) const;
  // Cubic Lagrange interpolation on the 4 x 4 x 4 nodes around the point
  // (fourth order for smooth fields; non-uniform weights in y, the stencil
  // shifted inward at the walls). Needs two ghost planes in z.
  [[nodiscard]] double cubic_value(const Field3& f, Staggering where, const Vec3& r) const;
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
  [[nodiscard]] static double value_at(const Field3& f, const Stencil& s);

private:
  const ChannelGrid& g_;
};

} // namespace salto
