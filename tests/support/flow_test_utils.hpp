#pragma once
// Shared helpers of the flow verification tests.
#include <cmath>
#include <functional>
#include <vector>

#include "core/mpi_comm.hpp"
#include "flow/channel_flow.hpp"

namespace salto::test {

// A channel grid nx x ny x nz over lx x 2 x lz with tanh stretching.
inline GridSpec channel_spec(int nx, int ny, int nz, double lx, double lz, double stretching) {
  GridSpec s;
  s.nx = nx;
  s.ny = ny;
  s.nz = nz;
  s.lx = lx;
  s.lz = lz;
  s.stretching = stretching;
  return s;
}

inline void run_to(ChannelFlow& flow, double t_end, double dt) {
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int s = 0; s < n; ++s)
    flow.step_with_dt(dt);
}

// Max-norm error of one staggered component against f(x, y, z) at its points.
enum class At { UFace, VFace, WFace };
inline double max_error(const ChannelGrid& g, const Field3& f, At at,
                        const std::function<double(double, double, double)>& exact) {
  double e = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = (at == At::VFace ? 1 : 0); j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = at == At::UFace ? g.x_face(i) : g.x_centre(i);
        const double y = at == At::VFace ? g.y_face[j] : g.yc(j);
        const double z = at == At::WFace ? g.z_face(k) : g.z_centre(k);
        e = std::max(e, std::abs(f(i, j, k) - exact(x, y, z)));
      }
  return Comm().max(e);
}

inline double observed_order(double coarse_error, double fine_error, double ratio = 2.0) {
  return std::log(coarse_error / fine_error) / std::log(ratio);
}

} // namespace salto::test
