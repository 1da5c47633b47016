#include "particles/grain_flight.hpp"

#include <array>
#include <cmath>

#if defined(SALTO_LIBMVEC_EXPM1) && defined(__AVX2__)
#include <immintrin.h>
// glibc's vector expm1 (libmvec), four lanes of AVX2 at a time, for a
// quarter of the calls: within 2 ulp of the scalar expm1 for kh in
// [1e-6, 200] (86 % of values identical), so results agree to rounding.
extern "C" __m256d salto_expm1_x4(__m256d) __asm__("_ZGVdN4v_expm1");
#define SALTO_VECTOR_EXPM1 1
#endif

#include "particles/drag.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/rotational_drag.hpp"

namespace salto {

namespace {
constexpr int kLanes = GrainFlight::kLanes;
// One value per grain of a block; a Lane3 is a vector, component by component.
using Lane = std::array<double, kLanes>;
using Lane3 = std::array<Lane, 3>;

void put(Lane3& to, int l, const Vec3& v) {
  for (int c = 0; c < 3; ++c)
    to[c][l] = v[c];
}
Vec3 at(const Lane3& from, int l) {
  return {from[0][l], from[1][l], from[2][l]};
}

// The flow at a block's grains, the parts the forces read.
struct SampleLanes {
  Lane3 u{}, u_top{}, u_bottom{}, vorticity{}, dudt{};
  void put(int l, const FluidSample& f, const SampleNeeds& needs) {
    salto::put(u, l, f.u);
    if (needs.top_bottom) salto::put(u_top, l, f.u_top), salto::put(u_bottom, l, f.u_bottom);
    if (needs.vorticity) salto::put(vorticity, l, f.vorticity);
    if (needs.dudt) salto::put(dudt, l, f.dudt);
  }
};

// The frozen rates at a block's grains: drag rate k (1/time), the other
// forces as an acceleration a, and the spin's relaxation rate.
struct RateLanes {
  Lane k{}, spin_rate{};
  Lane3 a{};
};

// A block's grains: positions, velocities, spins.
struct StateLanes {
  Lane3 x{}, u{}, spin{};
};

// 1 - e^{-k h} for a block's rates k: the decay of a relaxation over h.
Lane decay_over(const Lane& k, double h) {
  Lane decay;
#ifdef SALTO_VECTOR_EXPM1
  static_assert(kLanes % 4 == 0);
  const __m256d minus_h = _mm256_set1_pd(-h), sign = _mm256_set1_pd(-0.0);
  for (int l = 0; l < kLanes; l += 4) {
    const __m256d em1 = salto_expm1_x4(_mm256_mul_pd(_mm256_loadu_pd(&k[l]), minus_h));
    _mm256_storeu_pd(&decay[l], _mm256_xor_pd(em1, sign));
  }
#else
  for (int l = 0; l < kLanes; ++l)
    decay[l] = -std::expm1(-k[l] * h);
#endif
  return decay;
}

// phi1 = (1 - e^-z)/z and phi2 = (z - 1 + e^-z)/z^2 from em1 = 1 - e^-z,
// with their series near 0 (where the quotients lose their digits).
struct ExponentialFactors {
  double phi1, phi2;
};
ExponentialFactors exponential_factors(double z, double em1) {
  const double series1 = 1.0 - z / 2.0 + z * z / 6.0, series2 = 0.5 - z / 6.0 + z * z / 24.0;
  const double exact1 = em1 / z, exact2 = (z - em1) / (z * z);
  return {z < 1e-4 ? series1 : exact1, z < 1e-4 ? series2 : exact2};
}

// One component of the exact solution over h of du/dt = k (u_f - u) + a
// with k, u_f, a frozen (decay = 1 - e^{-kh}): stable and exact however small
// 1/k is against h.
struct Path {
  double x, u;
};
Path relaxed(double x0, double u0, double uf, double a, double h, double decay,
             ExponentialFactors e) {
  return {x0 + u0 * h + (uf - u0) * (h * (1.0 - e.phi1)) + a * (h * h * e.phi2),
          u0 + (uf - u0) * decay + a * (h * e.phi1)};
}

// With the step's own Basset part the acceleration is a + g (c - u_end)
// (c = u_f,end - w_last, g its gain per unit mass): linear in u_end, so
// solved for it exactly. Returns the acceleration to relax with.
double with_own_basset(double u0, double uf, double a, double h, double decay, ExponentialFactors e,
                       double c, double g) {
  const double u_end =
      (u0 + (uf - u0) * decay + (a + g * c) * (h * e.phi1)) / (1.0 + g * h * e.phi1);
  const double with_own = a + g * (c - u_end);
  return g != 0.0 ? with_own : a;
}

double squared_norm(const Lane3& v, int l) {
  return v[0][l] * v[0][l] + v[1][l] * v[1][l] + v[2][l] * v[2][l];
}
double squared_distance(const Lane3& a, const Lane3& b, int l) {
  const double d0 = a[0][l] - b[0][l], d1 = a[1][l] - b[1][l], d2 = a[2][l] - b[2][l];
  return d0 * d0 + d1 * d1 + d2 * d2;
}
} // namespace

GrainFlight::GrainFlight(const ParticleParams& params, const FlowSampler& flow,
                         const SampleNeeds& needs)
    : p_(params), flow_(flow), needs_(needs) {
  Forces& f = forces_;
  f.re_star = params.re_star();
  f.inverse_inertia = 1.0 / params.inertia();
  if (params.forces.has(Force::Weight)) f.weight_y = submerged_weight(params).y();
  f.lift = params.forces.has(Force::Lift);
  f.lift_factor = 0.75 * params.c_l;
  f.magnus = params.forces.has(Force::Magnus);
  f.magnus_thesis = params.magnus_form == MagnusForm::Thesis;
  f.drag = params.forces.has(Force::Drag);
  if (params.drag_cd_speed > 0.0)
    f.held_drag = 0.75 * yen_drag_coefficient(f.re_star * params.drag_cd_speed);
  f.fluid_acceleration =
      params.forces.has(Force::FluidAcceleration) || params.forces.has(Force::AddedMass);
  if (params.forces.has(Force::FluidAcceleration)) f.fluid_inertia += 1.0;
  if (params.forces.has(Force::AddedMass)) f.fluid_inertia += params.c_m;
  f.spin = params.spin;
  f.s = params.s();
}

namespace {
// The frozen rates at a block's grains (velocities and spins in g), each
// with its history force per unit volume in `basset`.
void rates(const GrainFlight::Forces& c, const SampleLanes& f, const StateLanes& g,
           const Lane3& basset, RateLanes& r) {
  Lane3 slip, spin_slip; // u_f - u and the spin relative to the fluid's rotation
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < kLanes; ++l) {
      slip[k][l] = f.u[k][l] - g.u[k][l];
      spin_slip[k][l] = 0.5 * f.vorticity[k][l] - g.spin[k][l];
    }
  Lane3 force = basset;
  for (int l = 0; l < kLanes; ++l)
    force[1][l] += c.weight_y;
  if (c.lift)
    for (int l = 0; l < kLanes; ++l) {
      const double top = squared_distance(f.u_top, g.u, l);
      const double bottom = squared_distance(f.u_bottom, g.u, l);
      force[1][l] += c.lift_factor * (top - bottom);
    }
  if (c.magnus && c.magnus_thesis)
    for (int l = 0; l < kLanes; ++l)
      force[1][l] += 0.75 * std::sqrt(squared_norm(slip, l)) * spin_slip[2][l];
  if (c.magnus && !c.magnus_thesis)
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3; // omega_r x (u_f - u)
      for (int l = 0; l < kLanes; ++l)
        force[k][l] += 0.75 * (spin_slip[k1][l] * slip[k2][l] - spin_slip[k2][l] * slip[k1][l]);
    }
  if (c.fluid_acceleration)
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < kLanes; ++l)
        force[k][l] += c.fluid_inertia * f.dudt[k][l];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < kLanes; ++l)
      r.a[k][l] = force[k][l] * c.inverse_inertia;
  if (c.drag && c.held_drag > 0.0)
    for (int l = 0; l < kLanes; ++l)
      r.k[l] = c.held_drag * std::sqrt(squared_norm(slip, l)) * c.inverse_inertia;
  if (c.drag && c.held_drag == 0.0)
    for (int l = 0; l < kLanes; ++l)
      r.k[l] = drag_factor(std::sqrt(squared_norm(slip, l)), c.re_star) * c.inverse_inertia;
  if (c.spin)
    for (int l = 0; l < kLanes; ++l)
      r.spin_rate[l] = spin_relaxation_rate(std::sqrt(squared_norm(spin_slip, l)), c.re_star, c.s);
}

// A block's grains relaxed over h from s0 (positions and velocities into e)
// with the drag rates k towards uf and the accelerations a; where g != 0
// with the step's own Basset part, g (c - u_end). The accelerations used
// into a_used.
void relax(const StateLanes& s0, const Lane3& uf, const Lane& k, const Lane3& a, const Lane& g,
           const Lane3& c, double h, StateLanes& e, Lane3& a_used) {
  const Lane em1 = decay_over(k, h);
  Lane phi1, phi2, decay;
  for (int l = 0; l < kLanes; ++l) {
    const double z = k[l] * h;
    const ExponentialFactors f = exponential_factors(z, em1[l]);
    phi1[l] = f.phi1, phi2[l] = f.phi2;
    decay[l] = z * f.phi1;
  }
  for (int q = 0; q < 3; ++q)
    for (int l = 0; l < kLanes; ++l) {
      const ExponentialFactors f{phi1[l], phi2[l]};
      const double u0 = s0.u[q][l];
      a_used[q][l] = with_own_basset(u0, uf[q][l], a[q][l], h, decay[l], f, c[q][l], g[l]);
      const Path p = relaxed(s0.x[q][l], u0, uf[q][l], a_used[q][l], h, decay[l], f);
      e.x[q][l] = p.x;
      e.u[q][l] = p.u;
    }
}

// A block's spins relaxed over h from s0 towards the fluid's rotation at
// `rate`; unchanged where the scene has no spin.
Lane3 relax_spin(bool spin, const Lane3& s0, const Lane3& fluid_rotation, const Lane& rate,
                 double h) {
  if (!spin) return s0;
  const Lane decay = decay_over(rate, h);
  Lane3 out;
  for (int q = 0; q < 3; ++q)
    for (int l = 0; l < kLanes; ++l)
      out[q][l] = s0[q][l] + (fluid_rotation[q][l] - s0[q][l]) * decay[l];
  return out;
}

// w (a + b) lane by lane (the corrector's means), and w a.
Lane scaled_sum(double w, const Lane& a, const Lane& b) {
  Lane out;
  for (int l = 0; l < kLanes; ++l)
    out[l] = w * (a[l] + b[l]);
  return out;
}
Lane3 scaled_sum(double w, const Lane3& a, const Lane3& b) {
  return {scaled_sum(w, a[0], b[0]), scaled_sum(w, a[1], b[1]), scaled_sum(w, a[2], b[2])};
}
Lane3 scaled(double w, const Lane3& a) {
  Lane3 out;
  for (int q = 0; q < 3; ++q)
    for (int l = 0; l < kLanes; ++l)
      out[q][l] = w * a[q][l];
  return out;
}
} // namespace

void GrainFlight::advance_lanes(const GrainState* start, const BassetForce* basset, int n, double h,
                                double t, Result* out) const {
  // Exponential Heun: predict with the rates at the start, correct with the
  // mean of the start and predicted rates. The Basset force is its mean over
  // the step; the step's own part, gain (w_end - w_last) with w_end = u_f - u
  // at the end, is taken implicitly: its gain grows as h^(-1/2), and taken
  // from the predicted end the step would be first order again. Lanes past n
  // hold zeros: their arithmetic is thrown away.
  StateLanes s0, s1, e;
  Lane3 history{}, last_slip{};
  Lane gain{};
  SampleLanes f0, f1;
  for (int l = 0; l < n; ++l) {
    put(s0.x, l, start[l].x), put(s0.u, l, start[l].u), put(s0.spin, l, start[l].spin);
    put(history, l, basset[l].history), put(last_slip, l, basset[l].last_slip);
    gain[l] = basset[l].gain * forces_.inverse_inertia;
    f0.put(l, flow_.sample(start[l].x, t, needs_), needs_);
  }
  // The own Basset part's c = u_f,end - w_last with the history's reference
  // velocity for u_f,end (zero where it integrates du_p/dt alone).
  const bool slip_history = !p_.basset_of_grain_acceleration;
  const auto own_reference = [&](const Lane3& uf) {
    Lane3 c;
    for (int q = 0; q < 3; ++q)
      for (int l = 0; l < kLanes; ++l)
        c[q][l] = (slip_history ? uf[q][l] : 0.0) - last_slip[q][l];
    return c;
  };
  RateLanes r0, r1;
  Lane3 a_used;
  rates(forces_, f0, s0, history, r0);
  relax(s0, f0.u, r0.k, r0.a, gain, own_reference(f0.u), h, s1, a_used);
  s1.spin = relax_spin(forces_.spin, s0.spin, scaled(0.5, f0.vorticity), r0.spin_rate, h);

  for (int l = 0; l < n; ++l)
    f1.put(l, flow_.sample(at(s1.x, l), t + h, needs_), needs_);
  rates(forces_, f1, s1, history, r1);
  const Lane k = scaled_sum(0.5, r0.k, r1.k);
  const Lane3 uf = scaled_sum(0.5, f0.u, f1.u);
  relax(s0, uf, k, scaled_sum(0.5, r0.a, r1.a), gain, own_reference(f1.u), h, e, a_used);
  e.spin = relax_spin(forces_.spin, s0.spin, scaled_sum(0.25, f0.vorticity, f1.vorticity),
                      scaled_sum(0.5, r0.spin_rate, r1.spin_rate), h);
  for (int l = 0; l < n; ++l) {
    Result& o = out[l];
    o.end = {at(e.x, l), at(e.u, l), at(e.spin, l)};
    o.slip_end = p_.history_variable(at(f1.u, l), o.end.u);
    o.k = k[l];
    o.uf = at(uf, l);
    o.a = at(a_used, l);
  }
}

double GrainFlight::first_crossing(const GrainState& start, const Result& step, double h,
                                   double level, GrainState& at) {
  auto along = [&](double tau, Vec3& x, Vec3& u) {
    const double z = step.k * tau;
    const ExponentialFactors f = exponential_factors(z, -std::expm1(-z));
    for (int q = 0; q < 3; ++q) {
      const Path p = relaxed(start.x[q], start.u[q], step.uf[q], step.a[q], tau, z * f.phi1, f);
      x[q] = p.x;
      u[q] = p.u;
    }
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
