#pragma once
// The wall-normal differences of the stretched staggered grid, the one
// definition every path reads (fd2's fused pass, the x-z schemes' terms, the
// RK update's explicit half of Crank-Nicolson, the implicit solve, and the
// y part of the pressure Laplacian in the fft, stencil and multigrid solvers): u and w live at the
// cell centres y_c(j), v on the faces y_f(j), dyf(j) = y_c(j) - y_c(j-1) the spacing across face j,
// dyc(j) cell j's height.
#include "core/grid.hpp"

namespace salto::wall_normal {

// a d2q/dy2 at a centre of row j = north (q_{j+1} - q_j) - south (q_j - q_{j-1}).
inline double centre_north(const ChannelGrid& g, int j, double a) {
  return a / (g.dyf(j + 1) * g.dyc(j));
}
inline double centre_south(const ChannelGrid& g, int j, double a) {
  return a / (g.dyf(j) * g.dyc(j));
}
// The same at face j (v), between rows j - 1 and j.
inline double face_north(const ChannelGrid& g, int j, double a) {
  return a / (g.dyc(j) * g.dyf(j));
}
inline double face_south(const ChannelGrid& g, int j, double a) {
  return a / (g.dyc(j - 1) * g.dyf(j));
}

// The convective flux of a centre quantity q (u or w) through the face
// between q and q_above, carried by v_face (v interpolated to q's x-z
// position on that face): the plain average of q times v.
inline double centre_flux(double q, double q_above, double v_face) {
  return 0.5 * (q_above + q) * v_face;
}
// v's own flux at the centre between faces v and v_above: (v there)^2.
inline double face_flux(double v, double v_above) {
  const double c = 0.5 * (v_above + v);
  return c * c;
}

} // namespace salto::wall_normal
