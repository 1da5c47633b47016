#include "coupling/les_sampler.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

namespace salto {

namespace {
using Stop = StaggeredInterpolator::Stop;

// Trilinear values of L adjacent doubles per node (a value's two levels, or
// all twelve derived values) at the stencil (x, y, z) from p (node of the
// stencil's lowest corner, first of the L values): one set of weights, L
// lanes the compiler vectorises.
// Single-precision records are read as floats and interpolated in double.
template <int L, class T>
inline void trilinear(const T* p, std::ptrdiff_t sx, std::ptrdiff_t sy, std::ptrdiff_t sz,
                      const Stop& x, const Stop& y, const Stop& z, double* out) {
  using Lanes = Eigen::Array<double, L, 1>;
  auto at = [&](std::ptrdiff_t o) -> Lanes {
    if constexpr (std::is_same_v<T, double>)
      return Eigen::Map<const Lanes>(p + o);
    else
      return Eigen::Map<const Eigen::Array<T, L, 1>>(p + o).template cast<double>();
  };
  auto lerp_lanes = [](const Lanes& lo, const Lanes& hi, double t) -> Lanes {
    return lo + t * (hi - lo);
  };
  const Lanes c00 = lerp_lanes(at(0), at(sx), x.f), c10 = lerp_lanes(at(sy), at(sy + sx), x.f);
  const Lanes c01 = lerp_lanes(at(sz), at(sz + sx), x.f);
  const Lanes c11 = lerp_lanes(at(sy + sz), at(sy + sz + sx), x.f);
  Eigen::Map<Lanes> result(out);
  result = lerp_lanes(lerp_lanes(c00, c10, y.f), lerp_lanes(c01, c11, y.f), z.f);
}
} // namespace

SnapshotSampler::SnapshotSampler(const ChannelGrid& g, double d_over_h, double time_origin,
                                 bool cubic, double crest_height, bool single)
    : g_(g), interp_(g), scale_(d_over_h), t0_(time_origin), crest_(crest_height), cubic_(cubic),
      single_(single) {
  if (single && cubic)
    throw std::logic_error("single-precision samples are read by trilinear interpolation only");
}

void SnapshotSampler::set_levels(const FlowLevels* levels) {
  if (single_ && levels != nullptr && !levels->has_single_copy())
    throw std::logic_error("single-precision samples need levels with a single-precision copy");
  levels_ = levels;
}

SnapshotSampler::Columns SnapshotSampler::columns(const Vec3& r) const {
  const double x = interp_.wrap_x(r.x()), z = interp_.near_slab_z(r.z());
  constexpr int e = FlowLevels::kVelocityGhosts;
  return {interp_.x_stop(x, true), interp_.x_stop(x, false), interp_.z_stop(z, true, e),
          interp_.z_stop(z, false, e), interp_.z_stop(z, false, 1)};
}

void SnapshotSampler::velocity_levels(const Columns& c, const Vec3& r, Stop& y_centre,
                                      double (&both)[3][2]) const {
  const auto& vel = levels_->velocity();
  y_centre = interp_.y_stop(r.y(), false);
  const Stop yf = interp_.y_stop(r.y(), true);
  // (A cubic stencil reads one row further up: within the margin top_row keeps.)
  if (std::max(y_centre.n, yf.n) > levels_->top_row())
    throw std::logic_error("a grain at y = " + std::to_string(r.y()) +
                           " h reads rows of the flow its levels were not given");
  if (cubic_) {
    for (int q = 0; q < 3; ++q)
      for (int slot = 0; slot < 2; ++slot)
        both[q][slot] = interp_.cubic_value(vel.view(2 * q + slot), static_cast<Staggering>(q), r);
    return;
  }
  if (single_)
    trilinear_velocity(levels_->velocity_single(), c, y_centre, yf, both);
  else
    trilinear_velocity(vel, c, y_centre, yf, both);
}

template <class Records>
void SnapshotSampler::trilinear_velocity(const Records& vel, const Columns& c, const Stop& yc,
                                         const Stop& yf, double (&both)[3][2]) {
  // u on (x face, y centre, z centre), v on (x centre, y face, z centre), w on (x centre, y centre,
  // z face).
  const Stop* stops[3][3] = {{&c.xf, &yc, &c.zc}, {&c.xc, &yf, &c.zc}, {&c.xc, &yc, &c.zf}};
  const std::ptrdiff_t sx = FlowLevels::kVelocityValues, sy = vel.stride_y(), sz = vel.stride_z();
  for (int q = 0; q < 3; ++q) {
    const Stop &x = *stops[q][0], &y = *stops[q][1], &z = *stops[q][2];
    trilinear<2>(vel.at(x.n, y.n, z.n) + 2 * q, sx, sy, sz, x, y, z, both[q]);
  }
}

void SnapshotSampler::prefetch(const Vec3& x, const SampleNeeds& needs) const {
  if (cubic_) return;
  const Vec3 r = to_channel(x);
  const Columns c = columns(r);
  // Rows j .. j + 2 and planes k .. k + 2 from the centres' stops cover the
  // faces' stencils too (a face stop is the centre's or one above); three
  // records of six doubles from the lower x span two or three lines.
  auto velocity_rows = [&](double y) {
    const Stop yc = interp_.y_stop(y, false);
    for (int k = c.zc.n; k <= c.zc.n + 2; ++k)
      for (int j = yc.n; j <= std::min(yc.n + 2, g_.ny); ++j) {
        if (single_) { // three records of six floats: one or two lines
          const float* row = levels_->velocity_single().at(c.xc.n, j, k);
          __builtin_prefetch(row);
          __builtin_prefetch(row + 16);
          continue;
        }
        const double* row = levels_->velocity().at(c.xc.n, j, k);
        __builtin_prefetch(row);
        __builtin_prefetch(row + 8);
        __builtin_prefetch(row + 16);
      }
  };
  velocity_rows(r.y());
  if (needs.top_bottom) {
    velocity_rows(r.y() + 0.5 * scale_);
    velocity_rows(r.y() - 0.5 * scale_);
  }
  if (needs.vorticity || needs.dudt) {
    const Stop yc = interp_.y_stop(r.y(), false);
    for (int k = c.zd.n; k <= c.zd.n + 1; ++k)
      for (int j = yc.n; j <= yc.n + 1; ++j) {
        if (single_) { // two records: 24 floats
          const float* row = levels_->derived_single().at(c.xc.n, j, k);
          __builtin_prefetch(row);
          __builtin_prefetch(row + 16);
          continue;
        }
        const double* row = levels_->derived().at(c.xc.n, j, k); // two records: 24 doubles
        for (int line = 0; line < 24; line += 8)
          __builtin_prefetch(row + line);
      }
  }
}

FluidSample SnapshotSampler::sample(const Vec3& x, double t, const SampleNeeds& needs) const {
  const Vec3 r = to_channel(x);
  const double tc = t0_ + t * scale_;
  const double t_a = levels_->earlier_time(), span = levels_->later_time() - t_a;
  const double alpha = span > 0.0 ? std::clamp((tc - t_a) / span, 0.0, 1.0) : 0.0;
  const int ea = levels_->earlier_slot(), lb = levels_->later_slot();
  auto mix = [&](const double(&both)[3][2]) {
    return Vec3((1.0 - alpha) * both[0][ea] + alpha * both[0][lb],
                (1.0 - alpha) * both[1][ea] + alpha * both[1][lb],
                (1.0 - alpha) * both[2][ea] + alpha * both[2][lb]);
  };
  // The grain's centre, top and bottom share their x and z stops.
  const Columns c = columns(r);
  FluidSample s;
  double at_centre[3][2];
  Stop y_centre{};
  velocity_levels(c, r, y_centre, at_centre);
  s.u = mix(at_centre);
  if (needs.top_bottom) {
    const Vec3 half(0.0, 0.5 * scale_, 0.0);
    double at_top[3][2], at_bottom[3][2];
    Stop unused{};
    velocity_levels(c, r + half, unused, at_top);
    velocity_levels(c, r - half, unused, at_bottom);
    s.u_top = mix(at_top);
    s.u_bottom = mix(at_bottom);
  }
  if (needs.vorticity || needs.dudt) {
    // wx wy wz cx cy cz at both levels, from the same eight nodes.
    double derived[FlowLevels::kDerivedValues];
    auto read = [&](const auto& d) {
      trilinear<FlowLevels::kDerivedValues>(d.at(c.xc.n, y_centre.n, c.zd.n),
                                            FlowLevels::kDerivedValues, d.stride_y(), d.stride_z(),
                                            c.xc, y_centre, c.zd, derived);
    };
    if (single_)
      read(levels_->derived_single());
    else
      read(levels_->derived());
    auto mixed = [&](int first) {
      Vec3 m;
      for (int q = 0; q < 3; ++q)
        m[q] =
            (1.0 - alpha) * derived[2 * (first + q) + ea] + alpha * derived[2 * (first + q) + lb];
      return m;
    };
    // Rates: channel units to particle units (u*/d = (u_tau/h) (h/d)).
    if (needs.vorticity) s.vorticity = scale_ * mixed(0);
    if (needs.dudt) {
      Vec3 dudt = Vec3::Zero();
      if (span > 0.0)
        for (int q = 0; q < 3; ++q)
          dudt[q] = (at_centre[q][lb] - at_centre[q][ea]) / span;
      s.dudt = scale_ * (dudt + mixed(3));
    }
  }
  return s;
}

} // namespace salto
