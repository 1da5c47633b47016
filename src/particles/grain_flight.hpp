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

class GrainFlight {
public:
  GrainFlight(const ParticleParams& params, const FlowSampler& flow, const SampleNeeds& needs);

  struct Result {
    GrainState end;
    Vec3 slip_end; // u_f - u at the end of the step, for the history integral
  };
  // Free flight over h from `start` at time t, with the Basset force
  // (per unit volume) held at `basset` over the step. Second order for smooth
  // flow, exact for frozen rates.
  [[nodiscard]] Result advance(const GrainState& start, const Vec3& basset, double h,
                               double t) const;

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
