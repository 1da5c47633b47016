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
// stable and exact however small 1/k is against h.
void relax(const Vec3& x0, const Vec3& u0, const Vec3& uf, double k, const Vec3& a, double h,
           Vec3& x, Vec3& u) {
  double phi1, phi2;
  exponential_factors(k * h, phi1, phi2);
  const double decay = k * h * phi1; // 1 - e^{-kh}
  u = u0 + (uf - u0) * decay + a * (h * phi1);
  x = x0 + u0 * h + (uf - u0) * (h * (1.0 - phi1)) + a * (h * h * phi2);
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

GrainFlight::Result GrainFlight::advance(const GrainState& start, const Vec3& basset, double h,
                                         double t) const {
  // Exponential Heun: predict with the rates at the start, correct with the
  // mean of the start and predicted rates.
  const FluidSample f0 = flow_.sample(start.x, t, needs_);
  const Rates r0 = rates(f0, start.u, start.spin, basset);
  Result out;
  GrainState& e = out.end;
  relax(start.x, start.u, f0.u, r0.k, r0.a, h, e.x, e.u);
  e.spin = relax_spin(start.spin, 0.5 * f0.vorticity, r0.spin_rate, h);
  const FluidSample f1 = flow_.sample(e.x, t + h, needs_);
  const Rates r1 = rates(f1, e.u, e.spin, basset);
  relax(start.x, start.u, 0.5 * (f0.u + f1.u), 0.5 * (r0.k + r1.k), 0.5 * (r0.a + r1.a), h, e.x,
        e.u);
  e.spin = relax_spin(start.spin, 0.25 * (f0.vorticity + f1.vorticity),
                      0.5 * (r0.spin_rate + r1.spin_rate), h);
  out.slip_end = f1.u - e.u;
  return out;
}

} // namespace salto
