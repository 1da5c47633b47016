#include "coupling/les_sampler.hpp"

#include <algorithm>

namespace salto {

SnapshotSampler::SnapshotSampler(const ChannelGrid& g, double d_over_h, double time_origin,
                                 bool cubic)
    : g_(g), interp_(g), scale_(d_over_h), t0_(time_origin), cubic_(cubic) {}

void SnapshotSampler::set_levels(const FlowSnapshot* earlier, const FlowSnapshot* later) {
  a_ = earlier;
  b_ = later;
}

Vec3 SnapshotSampler::velocity(const FlowSnapshot& s, const Vec3& r) const {
  constexpr int e = FlowSnapshot::kExtraPlanes;
  if (cubic_)
    return {interp_.cubic_value(s.u, Staggering::UFace, r, e),
            interp_.cubic_value(s.v, Staggering::VFace, r, e),
            interp_.cubic_value(s.w, Staggering::WFace, r, e)};
  return {interp_.value(s.u, Staggering::UFace, r, e), interp_.value(s.v, Staggering::VFace, r, e),
          interp_.value(s.w, Staggering::WFace, r, e)};
}

Vec3 SnapshotSampler::centred(const Field3& a, const Field3& b, const Field3& c,
                              const Vec3& r) const {
  return {interp_.value(a, Staggering::Centre, r), interp_.value(b, Staggering::Centre, r),
          interp_.value(c, Staggering::Centre, r)};
}

FluidSample SnapshotSampler::sample(const Vec3& x, double t, const SampleNeeds& needs) const {
  const Vec3 r = to_channel(x);
  const double tc = t0_ + t * scale_;
  const double span = b_->time - a_->time;
  const double alpha = span > 0.0 ? std::clamp((tc - a_->time) / span, 0.0, 1.0) : 0.0;
  auto both = [&](auto&& f) { return Vec3((1.0 - alpha) * f(*a_) + alpha * f(*b_)); };
  FluidSample s;
  const Vec3 ua = velocity(*a_, r), ub = a_ == b_ ? ua : velocity(*b_, r);
  s.u = (1.0 - alpha) * ua + alpha * ub;
  if (needs.top_bottom) {
    const Vec3 half(0.0, 0.5 * scale_, 0.0);
    s.u_top = both([&](const FlowSnapshot& q) { return velocity(q, r + half); });
    s.u_bottom = both([&](const FlowSnapshot& q) { return velocity(q, r - half); });
  }
  // Rates: channel units to particle units (u*/d = (u_tau/h) (h/d)).
  if (needs.vorticity)
    s.vorticity =
        scale_ * both([&](const FlowSnapshot& q) { return centred(q.wx, q.wy, q.wz, r); });
  if (needs.dudt) {
    const Vec3 dudt = span > 0.0 ? Vec3((ub - ua) / span) : Vec3::Zero();
    s.dudt =
        scale_ * (dudt + both([&](const FlowSnapshot& q) { return centred(q.cx, q.cy, q.cz, r); }));
  }
  return s;
}

} // namespace salto
