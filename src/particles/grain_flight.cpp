#include "particles/grain_flight.hpp"

#include <cmath>

#include "particles/drag.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/rotational_drag.hpp"

namespace salto {

namespace {
// phi1 = (1 - e^-z)/z and phi2 = (z - 1 + e^-z)/z^2, with their series near 0.
void exponential_factors(double z, double& phi1, double& phi2) {
  if (z < 1e-4) {
    phi1 = 1.0 - z / 2.0 + z * z / 6.0;
    phi2 = 0.5 - z / 6.0 + z * z / 24.0;
  } else {
    const double em1 = -std::expm1(-z);
    phi1 = em1 / z;
    phi2 = (z - em1) / (z * z);
  }
}

// Exact solution over h of du/dt = k (u_f - u) + a with k, u_f, a frozen:
// stable and exact however small 1/k is against h. With g > 0 the
// acceleration is a + g (c - u_end) (c = u_f,end - w_last: the step's own
// Basset part, g its gain per unit mass), solved for u_end: linear, so exact.
// Returns the acceleration it used.
Vec3 relax(const Vec3& x0, const Vec3& u0, const Vec3& uf, double k, Vec3 a, double h, Vec3& x,
           Vec3& u, const Vec3& c = Vec3::Zero(), double g = 0.0) {
  double phi1, phi2;
  exponential_factors(k * h, phi1, phi2);
  const double decay = k * h * phi1; // 1 - e^{-kh}
  if (g != 0.0) {
    const Vec3 u_end = (u0 + (uf - u0) * decay + (a + g * c) * (h * phi1)) / (1.0 + g * h * phi1);
    a += g * (c - u_end);
  }
  u = u0 + (uf - u0) * decay + a * (h * phi1);
  x = x0 + u0 * h + (uf - u0) * (h * (1.0 - phi1)) + a * (h * h * phi2);
  return a;
}

Vec3 relax_spin(const Vec3& s0, const Vec3& fluid_rotation, double rate, double h) {
  return s0 + (fluid_rotation - s0) * (-std::expm1(-rate * h));
}
} // namespace

GrainFlight::GrainFlight(const ParticleParams& params, const FlowSampler& flow,
                         const SampleNeeds& needs)
    : p_(params), flow_(flow), needs_(needs), re_star_(params.re_star()),
      inverse_inertia_(1.0 / params.inertia()),
      weight_(params.forces.has(Force::Weight) ? submerged_weight(params) : Vec3::Zero()),
      lift_(params.forces.has(Force::Lift)), magnus_(params.forces.has(Force::Magnus)),
      drag_(params.forces.has(Force::Drag)),
      fluid_inertia_(params.forces.has(Force::FluidAcceleration) ||
                     params.forces.has(Force::AddedMass)) {}

GrainFlight::Rates GrainFlight::rates(const FluidSample& f, const Vec3& u, const Vec3& spin,
                                      const Vec3& basset) const {
  Vec3 force = basset + weight_;
  if (lift_) force += lift_force(p_, f, u);
  if (magnus_) force += magnus_force(f, u, spin, p_.magnus_form);
  if (fluid_inertia_) force += fluid_inertia_force(p_, f);
  Rates r;
  r.a = force * inverse_inertia_;
  if (drag_) r.k = p_.drag_k((f.u - u).norm(), re_star_) * inverse_inertia_;
  r.spin_rate =
      p_.spin ? spin_relaxation_rate(relative_spin(f, spin).norm(), re_star_, p_.s()) : 0.0;
  return r;
}

void GrainFlight::advance_lanes(const GrainState* start, const BassetForce* basset, int n, double h,
                                double t, Result* out) const {
  // Exponential Heun: predict with the rates at the start, correct with the
  // mean of the start and predicted rates. The Basset force is its mean over
  // the step; the step's own part, gain (w_end - w_last) with w_end = u_f - u
  // at the end, is taken implicitly: its gain grows as h^(-1/2), and taken
  // from the predicted end the step would be first order again.
  FluidSample f0[kLanes], f1[kLanes];
  Rates r0[kLanes], r1[kLanes];
  for (int l = 0; l < n; ++l)
    f0[l] = flow_.sample(start[l].x, t, needs_);
  for (int l = 0; l < n; ++l)
    r0[l] = rates(f0[l], start[l].u, start[l].spin, basset[l].history);
  for (int l = 0; l < n; ++l) {
    GrainState& e = out[l].end;
    relax(start[l].x, start[l].u, f0[l].u, r0[l].k, r0[l].a, h, e.x, e.u,
          p_.history_reference(f0[l].u) - basset[l].last_slip, basset[l].gain * inverse_inertia_);
    e.spin = relax_spin(start[l].spin, 0.5 * f0[l].vorticity, r0[l].spin_rate, h);
  }
  for (int l = 0; l < n; ++l)
    f1[l] = flow_.sample(out[l].end.x, t + h, needs_);
  for (int l = 0; l < n; ++l)
    r1[l] = rates(f1[l], out[l].end.u, out[l].end.spin, basset[l].history);
  for (int l = 0; l < n; ++l) {
    Result& o = out[l];
    GrainState& e = o.end;
    const Vec3 uf = 0.5 * (f0[l].u + f1[l].u);
    const double k = 0.5 * (r0[l].k + r1[l].k);
    const Vec3 a = relax(start[l].x, start[l].u, uf, k, 0.5 * (r0[l].a + r1[l].a), h, e.x, e.u,
                         p_.history_reference(f1[l].u) - basset[l].last_slip,
                         basset[l].gain * inverse_inertia_);
    e.spin = relax_spin(start[l].spin, 0.25 * (f0[l].vorticity + f1[l].vorticity),
                        0.5 * (r0[l].spin_rate + r1[l].spin_rate), h);
    o.slip_end = p_.history_variable(f1[l].u, e.u);
    o.k = k;
    o.uf = uf;
    o.a = a;
  }
}

double GrainFlight::first_crossing(const GrainState& start, const Result& step, double h,
                                   double level, GrainState& at) {
  auto along = [&](double tau, Vec3& x, Vec3& u) {
    relax(start.x, start.u, step.uf, step.k, step.a, tau, x, u);
  };
  Vec3 x, u;
  // The first of eight stops below the level brackets the crossing (a path
  // that rises first and comes down needs a stop after its top), then bisection.
  constexpr int kStops = 8, kHalvings = 50;
  double lo = 0.0, hi = h;
  for (int i = 1; i <= kStops; ++i) {
    const double tau = h * i / kStops;
    along(tau, x, u);
    if (x.y() < level) {
      hi = tau;
      break;
    }
    lo = tau;
  }
  for (int n = 0; n < kHalvings && hi - lo > 1e-15 * h; ++n) {
    const double mid = 0.5 * (lo + hi);
    along(mid, x, u);
    (x.y() < level ? hi : lo) = mid;
  }
  along(hi, at.x, at.u);
  at.x.y() = level;
  const double lambda = hi / h;
  at.spin = start.spin + lambda * (step.end.spin - start.spin);
  return hi;
}

} // namespace salto
