#include "coupling/les_sampler.hpp"

#include <algorithm>

namespace salto {

SnapshotSampler::SnapshotSampler(const ChannelGrid& g, double d_over_h, double time_origin,
                                 bool cubic, double crest_height)
    : g_(g), interp_(g), scale_(d_over_h), t0_(time_origin), crest_(crest_height), cubic_(cubic) {}

void SnapshotSampler::set_levels(const FlowSnapshot* earlier, const FlowSnapshot* later) {
  a_ = earlier;
  b_ = later;
}

SnapshotSampler::Columns SnapshotSampler::columns(const Vec3& r) const {
  using Stop = StaggeredInterpolator::Stop;
  const double x = interp_.wrap_x(r.x()), z = interp_.near_slab_z(r.z());
  constexpr int e = FlowSnapshot::kVelocityGhosts;
  const Stop xf = interp_.x_stop(x, true), xc = interp_.x_stop(x, false);
  return {xf, xc, interp_.z_stop(z, true, e), interp_.z_stop(z, false, e),
          interp_.z_stop(z, false, 1)};
}

void SnapshotSampler::velocity_levels(const Columns& c, const Vec3& r, Vec3& at_a,
                                      Vec3& at_b) const {
  const NodeRecords<3>&va = a_->velocity, &vb = b_->velocity;
  if (cubic_) {
    for (int q = 0; q < 3; ++q) {
      const auto where = static_cast<Staggering>(q); // UFace, VFace, WFace
      at_a[q] = interp_.cubic_value(va.view(q), where, r);
      at_b[q] = a_ == b_ ? at_a[q] : interp_.cubic_value(vb.view(q), where, r);
    }
    return;
  }
  const auto yc = interp_.y_stop(r.y(), false), yf = interp_.y_stop(r.y(), true);
  using Stop = StaggeredInterpolator::Stop;
  const Stop stops[3][3] = {{c.xf, yc, c.zc}, {c.xc, yf, c.zc}, {c.xc, yc, c.zf}};
  const FieldView a0 = va.view(0);
  const std::ptrdiff_t sx = a0.sx, sy = a0.sy, sz = a0.sz;
  const double* base_b = vb.view(0).origin;
  auto lerp = [](double lo, double hi, double t) { return lo + t * (hi - lo); };
  for (int q = 0; q < 3; ++q) {
    const Stop &x = stops[q][0], &y = stops[q][1], &z = stops[q][2];
    const std::ptrdiff_t o = x.n * sx + y.n * sy + z.n * sz + q;
    // The same eight nodes of both levels (the trilinear form of value_at).
    auto trilinear = [&](const double* p) {
      p += o;
      const double c00 = lerp(p[0], p[sx], x.f), c10 = lerp(p[sy], p[sy + sx], x.f);
      const double c01 = lerp(p[sz], p[sz + sx], x.f);
      const double c11 = lerp(p[sy + sz], p[sy + sz + sx], x.f);
      return lerp(lerp(c00, c10, y.f), lerp(c01, c11, y.f), z.f);
    };
    at_a[q] = trilinear(a0.origin);
    at_b[q] = a_ == b_ ? at_a[q] : trilinear(base_b);
  }
}

void SnapshotSampler::prefetch_velocity(const Columns& c, double y) const {
  const auto yc = interp_.y_stop(y, false), yf = interp_.y_stop(y, true);
  const int i = std::min(c.xf.n, c.xc.n);
  const int j0 = std::min(yc.n, yf.n), j1 = std::max(yc.n, yf.n) + 1;
  const int k0 = std::min(c.zc.n, c.zf.n), k1 = std::max(c.zc.n, c.zf.n) + 1;
  for (const FlowSnapshot* level : {a_, b_}) {
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j) {
        const double* row = level->velocity.at(i, j, k);
        __builtin_prefetch(row);
        __builtin_prefetch(row + 8); // three records of 3 doubles span two lines
      }
    if (a_ == b_) break;
  }
}

void SnapshotSampler::prefetch(const Vec3& x, const SampleNeeds& needs) const {
  if (cubic_) return;
  const Vec3 r = to_channel(x);
  const Columns c = columns(r);
  prefetch_velocity(c, r.y());
  if (needs.top_bottom) {
    prefetch_velocity(c, r.y() + 0.5 * scale_);
    prefetch_velocity(c, r.y() - 0.5 * scale_);
  }
  if (needs.vorticity || needs.dudt) {
    const auto y = interp_.y_stop(r.y(), false);
    for (const FlowSnapshot* level : {a_, b_})
      for (int k = c.zd.n; k <= c.zd.n + 1; ++k)
        for (int j = y.n; j <= y.n + 1; ++j) {
          const double* row = level->derived.at(c.xc.n, j, k);
          __builtin_prefetch(row);
          __builtin_prefetch(row + 8); // two records of 6 doubles span two or three lines
          __builtin_prefetch(row + 11);
        }
  }
}

FluidSample SnapshotSampler::sample(const Vec3& x, double t, const SampleNeeds& needs) const {
  const Vec3 r = to_channel(x);
  const double tc = t0_ + t * scale_;
  const double span = b_->time - a_->time;
  const double alpha = span > 0.0 ? std::clamp((tc - a_->time) / span, 0.0, 1.0) : 0.0;
  auto mix = [&](const Vec3& va, const Vec3& vb) { return Vec3((1.0 - alpha) * va + alpha * vb); };
  // The grain's centre, top and bottom share their x and z stops.
  const Columns c = columns(r);
  FluidSample s;
  Vec3 ua, ub;
  velocity_levels(c, r, ua, ub);
  s.u = mix(ua, ub);
  if (needs.top_bottom) {
    const Vec3 half(0.0, 0.5 * scale_, 0.0);
    Vec3 ta, tb, ba, bb;
    velocity_levels(c, r + half, ta, tb);
    velocity_levels(c, r - half, ba, bb);
    s.u_top = mix(ta, tb);
    s.u_bottom = mix(ba, bb);
  }
  if (needs.vorticity || needs.dudt) {
    // Rates: channel units to particle units (u*/d = (u_tau/h) (h/d)).
    const auto y = interp_.y_stop(r.y(), false);
    const StaggeredInterpolator::Stencil sc{c.xc.n, y.n, c.zd.n, c.xc.f, y.f, c.zd.f};
    // Six values at the same eight nodes of one level: wx wy wz cx cy cz.
    auto derived_at = [&](const FlowSnapshot& q, int first) {
      const NodeRecords<6>& d = q.derived;
      return Vec3(StaggeredInterpolator::value_at(d.view(first), sc),
                  StaggeredInterpolator::value_at(d.view(first + 1), sc),
                  StaggeredInterpolator::value_at(d.view(first + 2), sc));
    };
    if (needs.vorticity) s.vorticity = scale_ * mix(derived_at(*a_, 0), derived_at(*b_, 0));
    if (needs.dudt) {
      const Vec3 dudt = span > 0.0 ? Vec3((ub - ua) / span) : Vec3::Zero();
      s.dudt = scale_ * (dudt + mix(derived_at(*a_, 3), derived_at(*b_, 3)));
    }
  }
  return s;
}

} // namespace salto
