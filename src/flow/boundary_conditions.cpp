#include "core/halo.hpp"
#include "flow/flow_state.hpp"

namespace salto {

void apply_boundary_conditions(FlowState& s, WallCondition bottom, WallCondition top,
                               MPI_Comm comm) {
  const int nx = s.u.nx(), ny = s.u.ny(), nzl = s.u.nz_local();
  const double sb = bottom == WallCondition::NoSlip ? -1.0 : 1.0;
  const double st = top == WallCondition::NoSlip ? -1.0 : 1.0;
  for (int k = 0; k < nzl; ++k)
    for (int i = 0; i < nx; ++i) {
      s.u(i, -1, k) = sb * s.u(i, 0, k);
      s.u(i, ny, k) = st * s.u(i, ny - 1, k);
      s.w(i, -1, k) = sb * s.w(i, 0, k);
      s.w(i, ny, k) = st * s.w(i, ny - 1, k);
      s.v(i, -1, k) = 0.0;
      s.v(i, 0, k) = 0.0;
      s.v(i, ny, k) = 0.0;
    }
  exchange_halo({&s.u, &s.v, &s.w}, comm);
}

} // namespace salto
