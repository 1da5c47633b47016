#pragma once
// The free-flight forces other than drag and Basset, per unit particle volume
// (units rho u*^2/d), each one switchable (physics-reference.md section 2.1):
//   weight:        -(1/tau*) e_y
//   lift:          (3/4) C_L (|u_r,top|^2 - |u_r,bottom|^2) e_y  (Nino & Garcia 1994)
//   Magnus:        (3/4) (omega_r x u_r), omega_r = curl(u)/2 - omega_p (or the
//                  thesis's eq. 10: (3/4) |u_r| omega_r,z e_y, vertical only)
//   fluid accel.:  Du/Dt (pressure gradient and viscous stress of the undisturbed flow)
//   added mass:    C_m Du/Dt (its -C_m du_p/dt sits on the left-hand side)
#include "particles/flow_sampler.hpp"
#include "particles/particle_params.hpp"

namespace salto {

inline Vec3 submerged_weight(const ParticleParams& p) {
  return Vec3(0.0, -1.0 / p.tau_star, 0.0);
}

inline Vec3 lift_force(const ParticleParams& p, const FluidSample& f, const Vec3& up) {
  const double top = (f.u_top - up).squaredNorm(), bottom = (f.u_bottom - up).squaredNorm();
  return Vec3(0.0, 0.75 * p.c_l * (top - bottom), 0.0);
}

inline Vec3 relative_spin(const FluidSample& f, const Vec3& spin) {
  return 0.5 * f.vorticity - spin;
}

inline Vec3 magnus_force(const FluidSample& f, const Vec3& up, const Vec3& spin,
                         MagnusForm form = MagnusForm::Vector) {
  const Vec3 omega_r = relative_spin(f, spin);
  if (form == MagnusForm::Thesis) return Vec3(0.0, 0.75 * (f.u - up).norm() * omega_r.z(), 0.0);
  return 0.75 * omega_r.cross(f.u - up);
}

// Fluid-acceleration and added-mass terms together: (1 + C_m) Du/Dt when both are on.
inline Vec3 fluid_inertia_force(const ParticleParams& p, const FluidSample& f) {
  double c = 0.0;
  if (p.forces.has(Force::FluidAcceleration)) c += 1.0;
  if (p.forces.has(Force::AddedMass)) c += p.c_m;
  return c * f.dudt;
}

} // namespace salto
