#pragma once
// Implicit (Crank-Nicolson) part of the wall-normal viscous term: solves
//   (I - c nu d2/dy2) q = rhs
// on every (i, k) line for u and w (cell centres, wall ghost by reflection) and
// for v (interior faces, v = 0 on the walls). One factorisation per coefficient.
#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"
#include "flow/tridiagonal.hpp"

namespace salto {

class WallNormalDiffusion {
public:
  WallNormalDiffusion(const ChannelGrid& g, WallCondition bottom, WallCondition top);
  // Solves in place on s.u, s.v, s.w for coefficient c * nu (c = beta_k dt).
  void solve(double c_nu, FlowState& s);

private:
  void factorise(double c_nu);
  const ChannelGrid& g_;
  WallCondition bottom_, top_;
  double factorised_for_ = -1.0;
  SharedTridiagonal centre_lines_, face_lines_;
};

} // namespace salto
