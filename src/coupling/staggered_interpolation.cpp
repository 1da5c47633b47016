#include "coupling/staggered_interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

bool StaggeredInterpolator::owns(double z) const {
  const double zw = z - g_.lz * std::floor(z / g_.lz);
  return zw >= g_.k0 * g_.dz && zw < (g_.k0 + g_.nz_local) * g_.dz;
}

StaggeredInterpolator::Stencil StaggeredInterpolator::locate(Staggering where, const Vec3& r,
                                                             int ghosts_z) const {
  const int extra_planes = ghosts_z - 1; // beyond the one every field has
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

double StaggeredInterpolator::value(const Field3& f, Staggering where, const Vec3& r) const {
  return value_at(f, locate(where, r, f.ghosts_z()));
}

double StaggeredInterpolator::value_at(const Field3& f, const Stencil& s) {
  const double* p = f.data() + f.index(s.i, s.j, s.k);
  const std::ptrdiff_t sy = f.stride_y(), sz = f.stride_z();
  auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
  const double c00 = lerp(p[0], p[1], s.fx), c10 = lerp(p[sy], p[sy + 1], s.fx);
  const double c01 = lerp(p[sz], p[sz + 1], s.fx), c11 = lerp(p[sy + sz], p[sy + sz + 1], s.fx);
  return lerp(lerp(c00, c10, s.fy), lerp(c01, c11, s.fy), s.fz);
}

namespace {
// Lagrange weights of the nodes x[0..3] at the point t.
void lagrange4(const double* x, double t, double* w) {
  for (int a = 0; a < 4; ++a) {
    double v = 1.0;
    for (int b = 0; b < 4; ++b)
      if (b != a) v *= (t - x[b]) / (x[a] - x[b]);
    w[a] = v;
  }
}
} // namespace

double StaggeredInterpolator::cubic_value(const Field3& f, Staggering where, const Vec3& r) const {
  const int g = f.ghosts_z();
  const Stencil s = locate(where, r, g);
  // x and z uniform: nodes at -1, 0, 1, 2 cells from the base node.
  double wx[4], wz[4], wy[4];
  const double uni[4] = {-1.0, 0.0, 1.0, 2.0};
  lagrange4(uni, s.fx, wx);
  // z: stored planes -g..nz_local + g - 1; shift the stencil inward for
  // points a little outside the slab.
  const int kz0 = std::clamp(s.k - 1, -g, g_.nz_local + g - 4);
  double zn[4];
  for (int a = 0; a < 4; ++a)
    zn[a] = kz0 + a - s.k;
  lagrange4(zn, s.fz, wz);
  // y: the four nodes around the point, kept inside the stored rows.
  const bool face = where == Staggering::VFace;
  const int lo = face ? 0 : -1, hi = g_.ny; // stored rows: faces 0..ny, centres -1..ny
  const int j0 = std::clamp(s.j - 1, lo, hi - 3);
  double yn[4];
  for (int a = 0; a < 4; ++a)
    yn[a] = face ? g_.y_face[j0 + a] : g_.yc(j0 + a);
  const double y = face ? g_.y_face[s.j] + s.fy * (g_.y_face[s.j + 1] - g_.y_face[s.j])
                        : g_.yc(s.j) + s.fy * (g_.yc(s.j + 1) - g_.yc(s.j));
  lagrange4(yn, y, wy);
  double sum = 0.0;
  for (int c = 0; c < 4; ++c) {
    const int k = kz0 + c;
    for (int b = 0; b < 4; ++b) {
      const int j = j0 + b;
      double line = 0.0;
      for (int a = 0; a < 4; ++a) {
        int i = s.i - 1 + a; // x is periodic and whole on every rank
        i = (i % g_.nx + g_.nx) % g_.nx;
        line += wx[a] * f(i, j, k);
      }
      sum += wz[c] * wy[b] * line;
    }
  }
  return sum;
}

} // namespace salto
