#pragma once
// One grain's equation of motion between contacts (physics-reference.md 2):
//   (s + C_m) du/dt = drag + lift + Magnus + fluid inertia + Basset + weight
//   d(omega)/dt     = rotational drag towards half the fluid vorticity
// in particle units (d, u*, d/u*). The drag is linear in the slip with a
// factor k(|u_f - u|), so over a step the velocity relaxes towards the fluid
// at rate k while the other forces act as a frozen acceleration a; the
// integrator solves that relaxation exactly (exponential Heun), which keeps
// stiff small grains (k h >> 1) stable at any step. No MPI, no grain store:
// the flow comes in through a FlowSampler.
#include "core/vec3.hpp"
#include "particles/flow_sampler.hpp"
#include "particles/particle_params.hpp"

namespace salto {

// Height of a grain's centre when it touches a bed crest (crests at y = 0), d.
inline constexpr double kContactLevel = 0.5;

// A grain's kinematic state: position (d), velocity (u*), spin (u*/d).
struct GrainState {
  Vec3 x, u, spin;
};

// The Basset force (per unit volume) over a step: its mean from the history
// already taken, plus the step's own part, linear in the slip w_end at its end.
struct BassetForce {
  Vec3 history = Vec3::Zero();
  Vec3 last_slip = Vec3::Zero(); // the slip the history ends with
  double gain = 0.0;
  [[nodiscard]] Vec3 with_end_slip(const Vec3& w_end) const {
    return history + gain * (w_end - last_slip);
  }
};

class GrainFlight {
public:
  GrainFlight(const ParticleParams& params, const FlowSampler& flow, const SampleNeeds& needs);

  struct Result {
    GrainState end;
    Vec3 slip_end; // the history's variable at the end of the step (u_f - u, or -u)
    // The corrector's frozen rates, which `end` solves for exactly: the drag
    // rate k, the fluid velocity relaxed towards and the other forces' acceleration.
    double k = 0.0;
    Vec3 uf = Vec3::Zero(), a = Vec3::Zero();
  };
  // Free flight over h from `start` at time t, with the Basset force's mean
  // over the step from `basset` (its own part from the predicted end slip).
  // Second order for smooth flow, exact for frozen rates.
  [[nodiscard]] Result advance(const GrainState& start, const BassetForce& basset, double h,
                               double t) const {
    Result out;
    advance_lanes(&start, &basset, 1, h, t, &out);
    return out;
  }
  // advance() for n <= kLanes grains at once, stage by stage: each grain's
  // arithmetic is advance()'s (bit for bit), and the grains' independent
  // chains of square roots, divisions and exponentials sit side by side for
  // the core to overlap, as their flow reads do.
  static constexpr int kLanes = 8;
  void advance_lanes(const GrainState* start, const BassetForce* basset, int n, double h, double t,
                     Result* out) const;

  // The first time in (0, h] at which the path of a step (its frozen rates
  // from `start`) comes down through height `level`, where the step ends below
  // it: on the path, not the chord, so a stiff grain that rises off the bed
  // and settles back inside one step lands where it does. Position and
  // velocity there in `at` (spin interpolated along the step).
  [[nodiscard]] static double first_crossing(const GrainState& start, const Result& step, double h,
                                             double level, GrainState& at);

private:
  // The frozen rates at one point: drag rate k (1/time), the other forces as
  // an acceleration a, and the spin relaxation rate.
  struct Rates {
    double k = 0.0, spin_rate = 0.0;
    Vec3 a = Vec3::Zero();
  };
  [[nodiscard]] Rates rates(const FluidSample& f, const Vec3& u, const Vec3& spin,
                            const Vec3& basset) const;

  const ParticleParams& p_;
  const FlowSampler& flow_;
  SampleNeeds needs_;
  // Constant over a run, read twice per step by every grain.
  double re_star_, inverse_inertia_;
  Vec3 weight_;
  bool lift_, magnus_, drag_, fluid_inertia_;
};

} // namespace salto
