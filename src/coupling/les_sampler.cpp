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

Vec3 SnapshotSampler::velocity(const FlowSnapshot& s, const Vec3& r) const {
  if (cubic_)
    return {interp_.cubic_value(s.u, Staggering::UFace, r),
            interp_.cubic_value(s.v, Staggering::VFace, r),
            interp_.cubic_value(s.w, Staggering::WFace, r)};
  return {interp_.value(s.u, Staggering::UFace, r), interp_.value(s.v, Staggering::VFace, r),
          interp_.value(s.w, Staggering::WFace, r)};
}

void SnapshotSampler::velocity_levels(const Vec3& r, Vec3& at_a, Vec3& at_b) const {
  if (cubic_) {
    at_a = velocity(*a_, r);
    at_b = a_ == b_ ? at_a : velocity(*b_, r);
    return;
  }
  constexpr int e = FlowSnapshot::kVelocityGhosts;
  const auto su = interp_.locate(Staggering::UFace, r, e);
  const auto sv = interp_.locate(Staggering::VFace, r, e);
  const auto sw = interp_.locate(Staggering::WFace, r, e);
  auto at = [&](const FlowSnapshot& q) {
    return Vec3(StaggeredInterpolator::value_at(q.u, su), StaggeredInterpolator::value_at(q.v, sv),
                StaggeredInterpolator::value_at(q.w, sw));
  };
  at_a = at(*a_);
  at_b = a_ == b_ ? at_a : at(*b_);
}

FluidSample SnapshotSampler::sample(const Vec3& x, double t, const SampleNeeds& needs) const {
  const Vec3 r = to_channel(x);
  const double tc = t0_ + t * scale_;
  const double span = b_->time - a_->time;
  const double alpha = span > 0.0 ? std::clamp((tc - a_->time) / span, 0.0, 1.0) : 0.0;
  auto mix = [&](const Vec3& va, const Vec3& vb) { return Vec3((1.0 - alpha) * va + alpha * vb); };
  FluidSample s;
  Vec3 ua, ub;
  velocity_levels(r, ua, ub);
  s.u = mix(ua, ub);
  if (needs.top_bottom) {
    const Vec3 half(0.0, 0.5 * scale_, 0.0);
    Vec3 ta, tb, ba, bb;
    velocity_levels(r + half, ta, tb);
    velocity_levels(r - half, ba, bb);
    s.u_top = mix(ta, tb);
    s.u_bottom = mix(ba, bb);
  }
  if (needs.vorticity || needs.dudt) {
    // Rates: channel units to particle units (u*/d = (u_tau/h) (h/d)).
    const auto sc = interp_.locate(Staggering::Centre, r, 1);
    auto centred_at = [&](const Field3& f1, const Field3& f2, const Field3& f3) {
      return Vec3(StaggeredInterpolator::value_at(f1, sc), StaggeredInterpolator::value_at(f2, sc),
                  StaggeredInterpolator::value_at(f3, sc));
    };
    if (needs.vorticity)
      s.vorticity =
          scale_ * mix(centred_at(a_->wx, a_->wy, a_->wz), centred_at(b_->wx, b_->wy, b_->wz));
    if (needs.dudt) {
      const Vec3 dudt = span > 0.0 ? Vec3((ub - ua) / span) : Vec3::Zero();
      s.dudt = scale_ *
               (dudt + mix(centred_at(a_->cx, a_->cy, a_->cz), centred_at(b_->cx, b_->cy, b_->cz)));
    }
  }
  return s;
}

} // namespace salto
