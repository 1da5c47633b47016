#pragma once
// Eddy-viscosity subgrid models, Delta = (dx dy dz)^(1/3):
//   Smagorinsky with van Driest damping near the walls:
//     nu_t = (C_s Delta f)^2 |S|,  |S| = sqrt(2 S_ij S_ij),  f = 1 - exp(-y+/A+);
//   WALE (Nicoud & Ducros 1999), no damping needed (nu_t ~ y^3 at a wall and
//   0 in pure shear):
//     nu_t = (C_w Delta)^2 (Sd:Sd)^(3/2) / ((S:S)^(5/2) + (Sd:Sd)^(5/4)),
//     Sd_ij = (g_ik g_kj + g_jk g_ki)/2 - delta_ij g_kl g_lk / 3,  g_ij = du_i/dx_j;
// and the divergence of the SGS stress 2 nu_t S_ij added to the momentum
// right-hand side. nu_t lives at cell centres, the off-diagonal S_ij on the
// cell edges where the staggered differences put them.
#include <mpi.h>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"

namespace salto {

enum class SgsModel { Smagorinsky, Wale };

struct SgsParams {
  SgsModel model = SgsModel::Smagorinsky;
  double cs = 0.1;      // Smagorinsky constant
  double a_plus = 26.0; // van Driest damping constant (Smagorinsky only)
  double cw = 0.325;    // WALE constant (C_w^2 = 10.6 C_s^2 for C_s = 0.1)
};

class EddyViscosity {
public:
  EddyViscosity(const ChannelGrid& g, SgsParams params);
  // Computes nu_t from the current velocity; `u_tau` sets y+ for the damping.
  void update(const FlowState& s, double nu, double u_tau, MPI_Comm comm);
  // rhs += div(2 nu_t S) on the row (j, k) (uses the last update()); called from
  // the convection loop so the row is still in cache.
  void add_stress_divergence_row(const FlowState& s, int j, int k, MomentumRhs& rhs) const;
  [[nodiscard]] const Field3& nu_t() const { return nu_t_; }
  [[nodiscard]] double max_nu_t_over_dx2() const { return max_rate_; }

private:
  // nu_t on the cells of row (j, k) by WALE, from the staggered velocity.
  void wale_row(const FlowState& s, int j, int k, double* nu_t_row) const;
  const ChannelGrid& g_;
  SgsParams params_;
  Field3 nu_t_, s12_, s13_, s23_; // s_ij on edges become 2 nu_t s_ij after update()
  double max_rate_ = 0.0;         // max of nu_t (1/dx^2 + 1/dy^2 + 1/dz^2)
};

} // namespace salto
