#include "coupling/staggered_interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace salto {

bool StaggeredInterpolator::owns(double z) const {
  const double zw = z - g_.lz * std::floor(z / g_.lz);
  return zw >= g_.k0 * g_.dz && zw < (g_.k0 + g_.nz_local) * g_.dz;
}

StaggeredInterpolator::StaggeredInterpolator(const ChannelGrid& g)
    : g_(g), inv_dx_(1.0 / g.dx), inv_dz_(1.0 / g.dz) {
  double finest = 2.0;
  for (int j = 0; j < g.ny; ++j) {
    finest = std::min(finest, g.y_face[j + 1] - g.y_face[j]);
    inv_face_gap_.push_back(1.0 / (g.y_face[j + 1] - g.y_face[j]));
  }
  for (int j = -1; j < g.ny; ++j)
    inv_centre_gap_.push_back(1.0 / (g.yc(j + 1) - g.yc(j)));
  // Bins at most the finest cell, a million at the most (then the correction
  // in y_stop walks a few rows).
  const int bins = std::min(1 << 20, static_cast<int>(std::ceil(2.0 / finest)) + 1);
  bins_per_y_ = bins / 2.0;
  face_row_of_bin_.resize(static_cast<std::size_t>(bins) + 1);
  centre_row_of_bin_.resize(static_cast<std::size_t>(bins) + 1);
  for (int b = 0; b <= bins; ++b) {
    const double y = b / bins_per_y_;
    const auto f = std::upper_bound(g.y_face.begin(), g.y_face.end(), y);
    face_row_of_bin_[static_cast<std::size_t>(b)] =
        std::clamp(static_cast<int>(f - g.y_face.begin()) - 1, 0, g.ny - 1);
    const auto c = std::upper_bound(g.y_centre_.begin(), g.y_centre_.end(), y);
    centre_row_of_bin_[static_cast<std::size_t>(b)] =
        std::clamp(static_cast<int>(c - g.y_centre_.begin()) - 2, -1, g.ny - 1);
  }
}

StaggeredInterpolator::Stencil StaggeredInterpolator::locate(Staggering where, const Vec3& r,
                                                             int ghosts_z) const {
  const Stop x = x_stop(wrap_x(r.x()), where == Staggering::UFace);
  const Stop y = y_stop(r.y(), where == Staggering::VFace);
  const Stop z = z_stop(near_slab_z(r.z()), where == Staggering::WFace, ghosts_z);
  return {x.n, y.n, z.n, x.f, y.f, z.f};
}

double StaggeredInterpolator::value(const Field3& f, Staggering where, const Vec3& r) const {
  return value_at(f, locate(where, r, f.ghosts_z()));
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

double StaggeredInterpolator::cubic_value(const FieldView& f, Staggering where,
                                          const Vec3& r) const {
  const int g = f.ghosts_z;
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
