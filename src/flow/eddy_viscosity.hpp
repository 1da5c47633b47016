#pragma once
// Eddy-viscosity subgrid models, Delta = (dx dy dz)^(1/3):
//   Smagorinsky with van Driest damping near the walls:
//     nu_t = (C_s Delta f)^2 |S|,  |S| = sqrt(2 S_ij S_ij),  f = 1 - exp(-y+/A+);
//   WALE (Nicoud & Ducros 1999), no damping needed (nu_t ~ y^3 at a wall and
//   0 in pure shear):
//     nu_t = (C_w Delta)^2 (Sd:Sd)^(3/2) / ((S:S)^(5/2) + (Sd:Sd)^(5/4)),
//     Sd_ij = (g_ik g_kj + g_jk g_ki)/2 - delta_ij g_kl g_lk / 3,  g_ij = du_i/dx_j;
//   dynamic Smagorinsky (Germano et al. 1991, Lilly 1992): nu_t = C(y) Delta^2 |S|,
//     C = <L_ij M_ij> / <M_ij M_ij> over each wall-parallel plane, clipped at 0,
//     L_ij = (u_i u_j)^ - u_i^ u_j^, M_ij = 2 Delta^2 ((|S| S_ij)^ - a^2 |S^| S_ij^),
//     ^ the [1/4 1/2 1/4] test filter in x and z (the second moment of a box
//     sqrt(6) cells wide, Lund 1997: a^2 = 6^(2/3));
// and the divergence of the SGS stress 2 nu_t S_ij added to the momentum
// right-hand side. nu_t lives at cell centres, the off-diagonal S_ij on the
// cell edges where the staggered differences put them.
#include <mpi.h>

#include <array>
#include <memory>
#include <vector>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/xz_terms.hpp"

namespace salto {

enum class SgsModel { Smagorinsky, Wale, Dynamic };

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
  // With `xz`, the x and z derivatives of the velocity are the high-order
  // scheme's (every model); without, the staggered second-order differences.
  void update(const FlowState& s, double nu, double u_tau, MPI_Comm comm,
              const XzStrain* xz = nullptr);
  // rhs += div(2 nu_t S) on the row (j, k) (uses the last update()); called from
  // the convection loop so the row is still in cache.
  void add_stress_divergence_row(const FlowState& s, int j, int k, MomentumRhs& rhs) const;
  [[nodiscard]] const Field3& nu_t() const { return nu_t_; }
  // The edge stresses 2 nu_t S_ij of the last update (12: x face, y face; 13:
  // x face, z face; 23: y face, z face).
  [[nodiscard]] const Field3& stress12() const { return s12_; }
  [[nodiscard]] const Field3& stress13() const { return s13_; }
  [[nodiscard]] const Field3& stress23() const { return s23_; }
  [[nodiscard]] double max_nu_t_over_dx2() const { return max_rate_; }
  void set_max_nu_t_over_dx2(double rate) { max_rate_ = rate; } // a continued run's
  // C(y) per cell row of the last update (dynamic model only).
  [[nodiscard]] const std::vector<double>& dynamic_coefficient() const { return coefficient_; }

private:
  // The off-diagonal S_ij on the cell edges of edge plane k (z faces k for
  // s13 and s23, z centres k for s12), from the staggered velocity.
  void edge_strain_plane(const FlowState& s, const XzStrain* xz, int k);
  // (C_s Delta f)^2 of cell row j, f the van Driest damping at its y+.
  [[nodiscard]] double damped_length2(int j, double nu, double u_tau) const;
  // nu_t = length2 |S| on the cells of row (j, k); with the dynamic model also
  // the centred S_ij its test filter reads.
  void smagorinsky_row(const FlowState& s, int j, int k, double length2, double* nu_t_row,
                       const XzStrain* xz);
  // nu_t on the cells of row (j, k) by WALE: the y derivatives from the
  // staggered velocity, the x and z ones the scheme's (xz) or the stencils'.
  void wale_row(const FlowState& s, int j, int k, double* nu_t_row, const XzStrain* xz) const;
  // Dynamic model: nu_t_ holds |S| and dyn_.s the centred S_ij on entry;
  // multiplies each plane by C(y) Delta^2.
  void apply_dynamic_coefficient(const FlowState& s, MPI_Comm comm);
  // 1/dx^2 + 1/dy^2 + 1/dz^2 of cell row j.
  [[nodiscard]] double diffusion_rate(int j) const;
  // max of nu_t diffusion_rate over the slab (the explicit diffusion limit).
  [[nodiscard]] double largest_diffusion_rate() const;
  // The edge S_ij become the stresses 2 nu_t S_ij (nu_t's halo exchanged).
  void edge_stresses(const FlowState& s);
  // The same for the edges of row (j, k): s12 (x face, y face j, z centre k)
  // if `s12`, s13 (x face, y centre j, z face k) if `s13`, s23 (x centre, y
  // face j, z face k) if `s23`; nu_t of the cells around them known.
  struct EdgeSet {
    bool s12, s13, s23;
  };
  void edge_stress_row(const FlowState& s, int j, int k, EdgeSet edges);
  const ChannelGrid& g_;
  SgsParams params_;
  Field3 nu_t_, s12_, s13_, s23_; // s_ij on edges become 2 nu_t s_ij after update()
  // Work fields of the dynamic model: centred velocity and strain (11 22 33 12 13 23).
  struct DynamicWork {
    std::array<Field3, 3> u;
    std::array<Field3, 6> s;
  };
  std::unique_ptr<DynamicWork> dyn_;
  std::vector<double> coefficient_; // C(y) of the last update (dynamic model)
  double max_rate_ = 0.0;           // max of nu_t (1/dx^2 + 1/dy^2 + 1/dz^2)
};

} // namespace salto
