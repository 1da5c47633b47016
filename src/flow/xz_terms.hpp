#pragma once
// The momentum terms and the projection with a high-order scheme in x and z
// (flow/xz_scheme.hpp), y kept as the second-order staggered differences of
// the stretched grid. The same divergence-form fluxes as fd2 (momentum_terms):
//   u: -Dx(u^c u^c - t11) - Dz(u^z w^x - t13) - Dy(<u>^y v^x - t12)
//   v: -Dx(<u>^y_w v^x - t12) - Dz(<w>^y_w v^z - t23) - Dy(v^c v^c - t22)
//   w: -Dx(u^z w^x - t13) - Dz(w^c w^c - t33) - Dy(<w>^y v^z - t23)
// with every x-z interpolation (^x, ^z, ^c) and x-z derivative the scheme's,
// products formed on the grid and their x-z derivatives summed in Fourier
// space, and the viscous x-z Laplacian the scheme's second derivative. With
// the spectral scheme the 2/3 rule removes the top third of the modes from
// the velocity at each projection, so every retained mode of a product is
// exact and the convection term conserves kinetic energy to round-off.
#include <array>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/poisson_fft.hpp"
#include "flow/xz_scheme.hpp"

namespace salto {

class EddyViscosity;

// The x and z velocity derivatives of the SGS strain rates, in the scheme:
// at the centres du/dx, dw/dz; on the edges dv/dx (x face, y face),
// du/dz and dw/dx (x face, z face), dv/dz (y face, z face). Halos filled.
struct XzStrain {
  explicit XzStrain(const ChannelGrid& g);
  Field3 dudx, dwdz, dvdx, dudz, dwdx, dvdz;
};

class XzTerms {
public:
  XzTerms(const ChannelGrid& g, XzScheme scheme, FftPoissonSolver& pressure, MPI_Comm comm);

  // The spectra of u, v, w the next calls read (2/3 rule applied if dealias).
  void transform_velocity(const FlowState& s, bool dealias = true);
  void strain_derivatives(XzStrain& out);
  // out = the explicit terms, as convection_and_diffusion (momentum_terms.hpp);
  // sgs and strain from this step's update when the SGS model is on.
  void convection_and_diffusion(const FlowState& s, double nu, bool include_y_diffusion,
                                const EddyViscosity* sgs, const XzStrain* strain, MomentumRhs& out);
  // u -= dt G phi with D G phi = D u / dt in the scheme; s.p = phi if
  // write_pressure; the 2/3 rule applied to u, v, w and phi (spectral). The
  // spectra of the projected velocity stay for the next transform_velocity's
  // callers (with shift_mean_u when the flow rate is held).
  void project(double dt, FlowState& s, bool write_pressure = true);
  // u += shift in the spectra kept by project.
  void shift_mean_u(double shift);
  // max |D u| over the grid, D the scheme's divergence.
  double max_divergence(const FlowState& s);

  [[nodiscard]] XzScheme scheme() const { return scheme_; }
  // max k'^2 of the modes kept along x and z (the explicit diffusion limit).
  [[nodiscard]] double max_second() const { return ox_.max_second + oz_.max_second; }

private:
  using Ops = std::vector<std::complex<double>>;
  // out = the inverse transform of in * fx[a] * fz[m] (an empty factor is 1).
  void to_physical(const Spectrum& in, const Ops& fx, const Ops& fz, Field3& out);
  void divergence_spectrum(double scale, Spectrum& out) const;
  void truncate(Spectrum& s) const;
  void flux_products(const FlowState& s, const EddyViscosity* sgs, const XzStrain* strain);
  void add_wall_normal_terms(const FlowState& s, double nu, bool include_y_diffusion,
                             const EddyViscosity* sgs, MomentumRhs& out) const;

  const ChannelGrid& g_;
  XzScheme scheme_;
  FftPoissonSolver& pressure_;
  XzTransform& fft_;
  MPI_Comm comm_;
  AxisOperators ox_, oz_;
  Spectrum u_hat_, v_hat_, w_hat_, phi_hat_;
  Spectrum xx_hat_, xz_hat_, zz_hat_, xy_hat_, yz_hat_; // the flux products' spectra
  // Interpolated velocities, then the flux products formed from them.
  Field3 uc_, uzf_, vxf_, vzf_, wxf_, wc_;
  Field3 xx_, xz_, zz_, xy_, yz_;
};

} // namespace salto
