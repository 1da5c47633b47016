#pragma once
// What a particle needs to know about the fluid at its position, in particle
// units (length d, velocity u*, time d/u*; y measured up from the crests of
// the bed grains). This is the particles' own interface; the samplers that
// implement it (log law, still water, live LES, replay) are in src/coupling.
#include "core/vec3.hpp"
#include "particles/particle_params.hpp"

namespace salto {

struct FluidSample {
  Vec3 u = Vec3::Zero();         // fluid velocity at the particle centre
  Vec3 u_top = Vec3::Zero();     // at the particle top (y + 1/2), for lift
  Vec3 u_bottom = Vec3::Zero();  // at the particle bottom (y - 1/2)
  Vec3 vorticity = Vec3::Zero(); // curl u
  Vec3 dudt = Vec3::Zero();      // fluid material derivative Du/Dt
};

// Which parts of a sample the scene's forces use: the rest is not computed.
struct SampleNeeds {
  bool top_bottom = true; // lift
  bool vorticity = true;  // Magnus, spin
  bool dudt = true;       // fluid acceleration, added mass
};

// The fluid velocity alone (a slip for the history force's reset, a mean).
inline constexpr SampleNeeds kVelocityOnly{false, false, false};

// What the forces and spin of a scene read from the flow.
inline SampleNeeds sample_needs(const ParticleParams& p) {
  SampleNeeds n;
  n.top_bottom = p.forces.has(Force::Lift);
  n.vorticity = p.forces.has(Force::Magnus) || p.spin;
  n.dudt = p.forces.has(Force::FluidAcceleration) || p.forces.has(Force::AddedMass);
  return n;
}

class FlowSampler {
public:
  virtual ~FlowSampler() = default;
  [[nodiscard]] virtual FluidSample sample(const Vec3& x, double t,
                                           const SampleNeeds& needs) const = 0;
  [[nodiscard]] FluidSample sample(const Vec3& x, double t) const { return sample(x, t, {}); }
  [[nodiscard]] virtual const char* name() const = 0;
  // A hint that x will be sampled soon: a sampler that reads the flow from
  // memory starts loading what it will need, so one grain's reads overlap
  // the previous grain's arithmetic.
  virtual void prefetch(const Vec3& /*x*/, const SampleNeeds& /*needs*/) const {}
  // True for a mean flow that is the same at every time and every x, z (one
  // sample describes it).
  [[nodiscard]] virtual bool steady_and_uniform() const { return false; }
};

} // namespace salto
