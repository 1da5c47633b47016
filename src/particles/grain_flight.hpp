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
  // advance() for n <= kLanes grains at once. The block's grains sit in
  // lanes, one array slot each, and every stage is one loop over the lanes:
  // straight-line arithmetic the compiler turns into vector instructions, so
  // the grains' square roots and divisions run side by side. A grain's
  // result does not depend on the others in its block, nor on n.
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

  // What the forces of a scene are, in the units the rates use: constant
  // over a run, read by every grain twice per step.
  struct Forces {
    double re_star = 0.0, inverse_inertia = 0.0;
    double weight_y = 0.0;      // submerged weight per unit volume (0 without it)
    double lift_factor = 0.0;   // 3/4 C_L
    double fluid_inertia = 0.0; // 1 + C_m, 1 or C_m, as the forces say
    double held_drag = 0.0;     // 3/4 C_D(Re* cd_speed) when C_D is held, else 0
    double s = 0.0;             // density ratio
    bool lift = false, magnus = false, magnus_thesis = false, drag = false;
    bool fluid_acceleration = false, spin = false;
  };

private:
  const ParticleParams& p_;
  const FlowSampler& flow_;
  SampleNeeds needs_;
  Forces forces_;
};

} // namespace salto
