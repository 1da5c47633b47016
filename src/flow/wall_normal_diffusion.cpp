#include "flow/wall_normal_diffusion.hpp"

#include "flow/wall_normal_stencil.hpp"

namespace salto {

WallNormalDiffusion::WallNormalDiffusion(const ChannelGrid& g, WallCondition bottom,
                                         WallCondition top)
    : g_(g), bottom_(bottom), top_(top) {}

void WallNormalDiffusion::factorise(double c_nu) {
  const int ny = g_.ny;
  std::vector<double> lo(ny), di(ny), up(ny);
  for (int j = 0; j < ny; ++j) {
    const double n = wall_normal::centre_north(g_, j, c_nu);
    const double s = wall_normal::centre_south(g_, j, c_nu);
    lo[j] = -s;
    up[j] = -n;
    di[j] = 1.0 + n + s;
  }
  // The ghost value is -q (no slip) or +q (free slip) of the wall cell.
  di[0] += (bottom_ == WallCondition::NoSlip ? 1.0 : -1.0) * (-lo[0]);
  di[ny - 1] += (top_ == WallCondition::NoSlip ? 1.0 : -1.0) * (-up[ny - 1]);
  centre_lines_ = SharedTridiagonal(lo, di, up);
  // v unknowns on faces j = 1..ny-1.
  const int nf = ny - 1;
  std::vector<double> flo(nf), fdi(nf), fup(nf);
  for (int r = 0; r < nf; ++r) {
    const int j = r + 1;
    const double n = wall_normal::face_north(g_, j, c_nu);
    const double s = wall_normal::face_south(g_, j, c_nu);
    flo[r] = -s;
    fup[r] = -n;
    fdi[r] = 1.0 + n + s;
  }
  face_lines_ = SharedTridiagonal(flo, fdi, fup);
  factorised_for_ = c_nu;
}

void WallNormalDiffusion::solve(double c_nu, FlowState& s) {
  if (c_nu != factorised_for_) factorise(c_nu);
  const int nx = g_.nx;
  const auto sy = s.u.stride_y();
  for (int k = 0; k < g_.nz_local; ++k) {
    centre_lines_.solve(s.u.data() + s.u.index(0, 0, k), sy, nx);
    centre_lines_.solve(s.w.data() + s.w.index(0, 0, k), sy, nx);
    face_lines_.solve(s.v.data() + s.v.index(0, 1, k), sy, nx);
  }
}

} // namespace salto
