#include "coupling/staggered_interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

bool StaggeredInterpolator::owns(double z) const {
  const double zw = z - g_.lz * std::floor(z / g_.lz);
  return zw >= g_.k0 * g_.dz && zw < (g_.k0 + g_.nz_local) * g_.dz;
}

StaggeredInterpolator::Stencil StaggeredInterpolator::locate(Staggering where, const Vec3& r,
                                                             int extra_planes) const {
  Stencil s{};
  const double x = r.x() - g_.lx * std::floor(r.x() / g_.lx);
  // The periodic image of z nearest this rank's slab (a predicted position may
  // sit just across the periodic seam).
  const double z_mid = (g_.k0 + 0.5 * g_.nz_local) * g_.dz;
  const double z = r.z() - g_.lz * std::floor((r.z() - z_mid) / g_.lz + 0.5);
  // x: faces at i dx, centres at (i + 1/2) dx; the ghost i = -1 and i = nx are periodic copies.
  const double xs = (where == Staggering::UFace) ? x / g_.dx : x / g_.dx - 0.5;
  s.i = std::clamp(static_cast<int>(std::floor(xs)), -1, g_.nx - 1);
  s.fx = xs - s.i;
  // z: local index relative to the slab start k0.
  const double zs = ((where == Staggering::WFace) ? z / g_.dz : z / g_.dz - 0.5) - g_.k0;
  s.k = std::clamp(static_cast<int>(std::floor(zs)), -1 - extra_planes,
                   g_.nz_local - 1 + extra_planes);
  s.fz = zs - s.k;
  s.k += extra_planes; // storage index
  // y: faces y_face[0..ny] for v, centres with their mirrored ghosts otherwise.
  const double y = std::clamp(r.y(), 0.0, 2.0);
  if (where == Staggering::VFace) {
    const auto it = std::upper_bound(g_.y_face.begin(), g_.y_face.end(), y);
    s.j = std::clamp(static_cast<int>(it - g_.y_face.begin()) - 1, 0, g_.ny - 1);
    s.fy = (y - g_.y_face[s.j]) / (g_.y_face[s.j + 1] - g_.y_face[s.j]);
  } else {
    // y_centre_[j + 1] holds y_c(j) for j = -1..ny.
    const auto it = std::upper_bound(g_.y_centre_.begin(), g_.y_centre_.end(), y);
    s.j = std::clamp(static_cast<int>(it - g_.y_centre_.begin()) - 2, -1, g_.ny - 1);
    s.fy = (y - g_.yc(s.j)) / (g_.yc(s.j + 1) - g_.yc(s.j));
  }
  return s;
}

double StaggeredInterpolator::value(const Field3& f, Staggering where, const Vec3& r,
                                    int extra_planes) const {
  const Stencil s = locate(where, r, extra_planes);
  const double* p = f.data() + f.index(s.i, s.j, s.k);
  const std::ptrdiff_t sy = f.stride_y(), sz = f.stride_z();
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double c00 = lerp(p[0], p[1], s.fx), c10 = lerp(p[sy], p[sy + 1], s.fx);
  const double c01 = lerp(p[sz], p[sz + 1], s.fx), c11 = lerp(p[sy + sz], p[sy + sz + 1], s.fx);
  return lerp(lerp(c00, c10, s.fy), lerp(c01, c11, s.fy), s.fz);
}

} // namespace salto
