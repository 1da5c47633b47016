// One grain's free flight on its own: no MPI, no ParticleSystem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "order_check.hpp"
#include "particles/drag.hpp"
#include "particles/grain_flight.hpp"
#include "particles/hydrodynamic_forces.hpp"
#include "particles/rotational_drag.hpp"

using namespace salto;

namespace {
// A steady linear shear u = (G y, 0, 0) with its vorticity (0, 0, -G).
class ShearSampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  explicit ShearSampler(double rate) : rate_(rate) {}
  [[nodiscard]] FluidSample sample(const Vec3& x, double, const SampleNeeds&) const override {
    FluidSample f;
    f.u = Vec3(rate_ * x.y(), 0.0, 0.0);
    f.u_top = Vec3(rate_ * (x.y() + 0.5), 0.0, 0.0);
    f.u_bottom = Vec3(rate_ * (x.y() - 0.5), 0.0, 0.0);
    f.vorticity = Vec3(0.0, 0.0, -rate_);
    return f;
  }
  [[nodiscard]] const char* name() const override { return "shear"; }

private:
  double rate_;
};

ParticleParams params(const std::vector<std::string>& forces) {
  ParticleParams p;
  p.forces = ForceSet::from_names(forces);
  return p;
}

// A block of grains that differ in height, velocity, spin and history.
struct VariedBlock {
  GrainState start[GrainFlight::kLanes];
  BassetForce basset[GrainFlight::kLanes];
  VariedBlock() {
    for (int l = 0; l < GrainFlight::kLanes; ++l) {
      start[l] = {Vec3(0.3 * l, 0.6 + 0.7 * l, -0.2 * l),
                  Vec3(4.0 - 0.5 * l, 1.5 - 0.4 * l, 0.1 * l),
                  Vec3(0.2 * l, -0.1 * l, 1.0 - 0.3 * l)};
      basset[l] = {Vec3(0.01 * l, -0.02 * l, 0.005), Vec3(0.5 - 0.1 * l, 0.2, -0.05 * l),
                   0.3 + 0.01 * l};
    }
  }
};

GrainState fly(const GrainFlight& flight, GrainState s, double h, double t_end) {
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int q = 0; q < n; ++q)
    s = flight.advance(s, BassetForce{}, h, q * h).end;
  return s;
}
} // namespace

TEST(GrainFlight, BallisticWithoutDragIsExact) {
  const ParticleParams p = params({"weight"});
  const ShearSampler flow(1.0);
  const GrainFlight flight(p, flow, sample_needs(p));
  const GrainState s0{Vec3(0.0, 10.0, 0.0), Vec3(3.0, 2.0, -1.0), Vec3::Zero()};
  const double h = 0.37, g = 1.0 / (p.tau_star * p.inertia());
  const GrainState e = flight.advance(s0, BassetForce{}, h, 0.0).end;
  EXPECT_NEAR(e.x.x(), 3.0 * h, 1e-13);
  EXPECT_NEAR(e.x.y(), 10.0 + 2.0 * h - 0.5 * g * h * h, 1e-12);
  EXPECT_NEAR(e.x.z(), -h, 1e-13);
  EXPECT_NEAR(e.u.y(), 2.0 - g * h, 1e-12);
}

TEST(GrainFlight, SecondOrderInTheStep) {
  // Drag, lift, Magnus and weight in a shear flow, with spin: every force the
  // integrator couples. Errors at t = 2 d/u* against a fine-step reference.
  const ParticleParams p = params({"weight", "drag", "lift", "magnus"});
  const ShearSampler flow(2.0);
  const GrainFlight flight(p, flow, sample_needs(p));
  const GrainState s0{Vec3(0.0, 5.0, 0.0), Vec3(4.0, 1.5, 0.3), Vec3(0.0, 0.0, 0.5)};
  const GrainState ref = fly(flight, s0, 1e-4, 2.0);
  double err[3];
  for (int n = 0; n < 3; ++n) {
    const GrainState e = fly(flight, s0, 0.1 / (1 << n), 2.0);
    err[n] = (e.x - ref.x).norm() + (e.u - ref.u).norm();
  }
  const double order = std::log2(err[1] / err[2]);
  std::printf("[ grain flight ] errors %.3e %.3e %.3e, order %.2f\n", err[0], err[1], err[2],
              order);
  EXPECT_TRUE(test::order_within(order, 2.0));
}

TEST(GrainFlight, StiffGrainRelaxesInOneStep) {
  // Re* = 1e-3: the response time is ~1e-4 d/u*, a thousandth of the step;
  // an explicit scheme would blow up, the exponential one lands on the fluid
  // velocity plus the settling drift.
  ParticleParams p = params({"weight", "drag"});
  p.rp = 1e-3 / std::sqrt(p.tau_star);
  const ShearSampler flow(1.0);
  const GrainFlight flight(p, flow, sample_needs(p));
  const GrainState s0{Vec3(0.0, 3.0, 0.0), Vec3(40.0, -30.0, 20.0), Vec3::Zero()};
  const GrainState e = fly(flight, s0, 0.1, 1.0);
  double settling = 0.0; // drag_factor(w) w = 1/tau*, by fixed point
  for (int it = 0; it < 100; ++it)
    settling = 1.0 / (p.tau_star * drag_factor(settling, p.re_star()));
  EXPECT_NEAR(e.u.y(), -settling, 1e-6 * settling);
  EXPECT_NEAR(e.u.x(), e.x.y(), 1e-3); // follows the shear flow at its height
  EXPECT_NEAR(e.u.z(), 0.0, 1e-9);
}

TEST(GrainFlight, BedCrossingOnThePathNotTheChord) {
  // A fine grain (response time a fifth of the step) leaves the bed upwards,
  // tops out and settles back through the contact level inside one step. The
  // chord from start to end crosses the level at once; the path crosses it
  // after the top. Reference: the same flight in 2000 steps, its first
  // crossing interpolated between the two steps around it.
  ParticleParams p = params({"weight", "drag"});
  p.rp = 1.4;
  const ShearSampler flow(0.0);
  const GrainFlight flight(p, flow, sample_needs(p));
  const GrainState s0{Vec3(0.0, kContactLevel, 0.0), Vec3(1.0, 1.0, 0.0), Vec3::Zero()};
  const double h = 0.5;
  const GrainFlight::Result step = flight.advance(s0, BassetForce{}, h, 0.0);
  ASSERT_LT(step.end.x.y(), kContactLevel);
  GrainState at;
  const double tau = GrainFlight::first_crossing(s0, step, h, kContactLevel, at);
  GrainState s = s0;
  double reference = -1.0;
  const int n = 2000;
  for (int q = 0; q < n && reference < 0.0; ++q) {
    const GrainState next = flight.advance(s, BassetForce{}, h / n, q * h / n).end;
    if (next.x.y() < kContactLevel)
      reference = (q + (s.x.y() - kContactLevel) / (s.x.y() - next.x.y())) * h / n;
    s = next;
  }
  std::printf("[ grain flight ] crossing at %.5f d/u* on the path, %.5f in 2000 steps\n", tau,
              reference);
  ASSERT_GT(reference, 0.0);
  EXPECT_NEAR(tau, reference, 0.05 * reference); // the step's frozen rates against the fine path
  EXPECT_GT(tau, 0.1 * h);
  EXPECT_DOUBLE_EQ(at.x.y(), kContactLevel);
  EXPECT_LT(at.u.y(), 0.0); // coming down
}

// A block of grains flown together is each grain flown alone, bit for bit:
// grains that differ in height, velocity, spin and history, every force on.
TEST(GrainFlight, BlockOfGrainsIsEachGrainAlone) {
  const ParticleParams p =
      params({"weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"});
  const ShearSampler flow(0.8);
  const GrainFlight flight(p, flow, sample_needs(p));
  constexpr int n = GrainFlight::kLanes;
  const VariedBlock block;
  const GrainState* start = block.start;
  const BassetForce* basset = block.basset;
  for (const int lanes : {n, 3, 1}) {
    GrainFlight::Result together[n];
    flight.advance_lanes(start, basset, lanes, 0.02, 1.5, together);
    for (int l = 0; l < lanes; ++l) {
      const GrainFlight::Result alone = flight.advance(start[l], basset[l], 0.02, 1.5);
      EXPECT_EQ(together[l].end.x, alone.end.x) << lanes << " lanes, grain " << l;
      EXPECT_EQ(together[l].end.u, alone.end.u) << lanes << " lanes, grain " << l;
      EXPECT_EQ(together[l].end.spin, alone.end.spin) << lanes << " lanes, grain " << l;
      EXPECT_EQ(together[l].slip_end, alone.slip_end);
      EXPECT_EQ(together[l].k, alone.k);
      EXPECT_EQ(together[l].uf, alone.uf);
      EXPECT_EQ(together[l].a, alone.a);
    }
  }
}

namespace {
// Every field of a sample non-zero and varying with place and time: the
// oracle below needs each force to act, not a consistent flow.
class BusySampler final : public FlowSampler {
public:
  using FlowSampler::sample;
  [[nodiscard]] FluidSample sample(const Vec3& x, double t, const SampleNeeds&) const override {
    FluidSample f;
    f.u = Vec3(3.0 * x.y() + std::sin(t), 0.4 * x.z() - 0.2, 0.3 * x.x() + 0.1);
    f.u_top = f.u + Vec3(1.5, 0.1, -0.2);
    f.u_bottom = f.u - Vec3(1.2, -0.1, 0.3);
    f.vorticity = Vec3(0.5 + 0.1 * x.x(), -0.3 * t, -3.0 + 0.2 * x.z());
    f.dudt = Vec3(std::cos(t), -0.5 * x.y(), 0.25);
    return f;
  }
  [[nodiscard]] const char* name() const override { return "busy"; }
};

// One exponential-Heun step of one grain written with the per-grain force
// laws of hydrodynamic_forces.hpp in vector form: the oracle for the lanes,
// which compute the same step component by component.
GrainFlight::Result vector_form_step(const ParticleParams& p, const FlowSampler& flow,
                                     const GrainState& s0, const BassetForce& b, double h,
                                     double t) {
  const SampleNeeds needs = sample_needs(p);
  const double inverse_inertia = 1.0 / p.inertia(), g = b.gain * inverse_inertia;
  struct Rates {
    double k, spin_rate;
    Vec3 a;
  };
  const auto rates = [&](const FluidSample& f, const Vec3& u, const Vec3& spin) {
    const Vec3 force = b.history + submerged_weight(p) + lift_force(p, f, u) +
                       magnus_force(f, u, spin, p.magnus_form) + fluid_inertia_force(p, f);
    return Rates{p.drag_k((f.u - u).norm()) * inverse_inertia,
                 spin_relaxation_rate(relative_spin(f, spin).norm(), p.re_star(), p.s()),
                 force * inverse_inertia};
  };
  const auto relax = [&](const Vec3& uf, double k, Vec3 a, const Vec3& c, GrainState& e) {
    const double z = k * h, em1 = -std::expm1(-z);
    const double phi1 = em1 / z, phi2 = (z - em1) / (z * z);
    const Vec3 u_end = (s0.u + (uf - s0.u) * em1 + (a + g * c) * (h * phi1)) / (1.0 + g * h * phi1);
    a += g * (c - u_end);
    e.u = s0.u + (uf - s0.u) * em1 + a * (h * phi1);
    e.x = s0.x + s0.u * h + (uf - s0.u) * (h * (1.0 - phi1)) + a * (h * h * phi2);
    return a;
  };
  const auto spun = [&](const Vec3& rotation, double rate) {
    return Vec3(s0.spin + (rotation - s0.spin) * -std::expm1(-rate * h));
  };
  const FluidSample f0 = flow.sample(s0.x, t, needs);
  const Rates r0 = rates(f0, s0.u, s0.spin);
  GrainState mid;
  relax(f0.u, r0.k, r0.a, f0.u - b.last_slip, mid);
  mid.spin = spun(0.5 * f0.vorticity, r0.spin_rate);
  const FluidSample f1 = flow.sample(mid.x, t + h, needs);
  const Rates r1 = rates(f1, mid.u, mid.spin);
  GrainFlight::Result out;
  out.uf = 0.5 * (f0.u + f1.u);
  out.k = 0.5 * (r0.k + r1.k);
  out.a = relax(out.uf, out.k, 0.5 * (r0.a + r1.a), f1.u - b.last_slip, out.end);
  out.end.spin = spun(0.25 * (f0.vorticity + f1.vorticity), 0.5 * (r0.spin_rate + r1.spin_rate));
  out.slip_end = f1.u - out.end.u;
  return out;
}

void expect_close(const Vec3& lanes, const Vec3& vector_form, double scale, const char* what,
                  int l) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(lanes[c], vector_form[c], 1e-13 * scale) << what << ", grain " << l << ", " << c;
}
} // namespace

// The lanes' step, component by component, is the vector form's step to
// rounding (1e-13 of each quantity's scale): the two differ only in the
// order of their additions and in which products the compiler fuses. Every
// force on, a Basset force with its own-step part, both Magnus forms.
TEST(GrainFlight, LanesAreTheVectorFormToRounding) {
  ParticleParams p =
      params({"weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"});
  const BusySampler flow;
  constexpr int n = GrainFlight::kLanes;
  const VariedBlock block;
  const GrainState* start = block.start;
  const BassetForce* basset = block.basset;
  for (const MagnusForm form : {MagnusForm::Vector, MagnusForm::Thesis}) {
    p.magnus_form = form;
    const GrainFlight flight(p, flow, sample_needs(p));
    GrainFlight::Result lanes[n];
    flight.advance_lanes(start, basset, n, 0.05, 0.7, lanes);
    for (int l = 0; l < n; ++l) {
      const GrainFlight::Result v = vector_form_step(p, flow, start[l], basset[l], 0.05, 0.7);
      expect_close(lanes[l].end.x, v.end.x, 10.0, "position", l);
      expect_close(lanes[l].end.u, v.end.u, 10.0, "velocity", l);
      expect_close(lanes[l].end.spin, v.end.spin, 10.0, "spin", l);
      expect_close(lanes[l].slip_end, v.slip_end, 10.0, "slip", l);
      expect_close(lanes[l].a, v.a, 10.0, "acceleration", l);
      EXPECT_NEAR(lanes[l].k, v.k, 1e-13 * v.k) << "drag rate, grain " << l;
    }
  }
}
