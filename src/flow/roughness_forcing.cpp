#include "flow/roughness_forcing.hpp"

#include <algorithm>
#include <cmath>

#include "core/mpi_comm.hpp"

namespace salto {

namespace {
// Fraction of [lo, hi] lying within `height` of either wall (y = 0 and y = 2).
double layer_fraction(double lo, double hi, double height) {
  const double below = std::clamp(height - lo, 0.0, hi - lo);
  const double above = std::clamp(hi - (2.0 - height), 0.0, hi - lo);
  return (below + above) / (hi - lo);
}
} // namespace

RoughnessForcing::RoughnessForcing(const ChannelGrid& g, RoughnessParams params)
    : g_(g), params_(params), f_centre_(g.ny, 0.0), f_face_(g.ny + 1, 0.0) {
  for (int j = 0; j < g.ny; ++j)
    f_centre_[j] = layer_fraction(g.y_face[j], g.y_face[j + 1], params.height);
  for (int j = 1; j < g.ny; ++j) // v's control volume spans the centres either side
    f_face_[j] = layer_fraction(g.yc(j - 1), g.yc(j), params.height);
}

void RoughnessForcing::add(const FlowState& s, MomentumRhs& rhs) const {
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j)
      add_row(s, j, k, rhs);
}

void RoughnessForcing::add_row(const FlowState& s, int j, int k, MomentumRhs& rhs) const {
  const double fc = params_.alpha * f_centre_[j], ff = params_.alpha * f_face_[j];
  if (fc == 0.0 && ff == 0.0) return;
  for (int i = 0; i < g_.nx; ++i) {
    rhs.u(i, j, k) -= fc * std::abs(s.u(i, j, k)) * s.u(i, j, k);
    rhs.w(i, j, k) -= fc * std::abs(s.w(i, j, k)) * s.w(i, j, k);
    rhs.v(i, j, k) -= ff * std::abs(s.v(i, j, k)) * s.v(i, j, k);
  }
}

double RoughnessForcing::max_rate(const FlowState& s) const {
  double m = 0.0;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j) {
      const double fc = params_.alpha * f_centre_[j], ff = params_.alpha * f_face_[j];
      if (fc == 0.0 && ff == 0.0) continue;
      for (int i = 0; i < g_.nx; ++i)
        m = std::max({m, fc * std::abs(s.u(i, j, k)), fc * std::abs(s.w(i, j, k)),
                      ff * std::abs(s.v(i, j, k))});
    }
  return m;
}

double RoughnessForcing::wall_parallel_drag(const FlowState& s, MPI_Comm comm) const {
  double sum = 0.0;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j) {
      if (f_centre_[j] == 0.0) continue;
      double line = 0.0;
      for (int i = 0; i < g_.nx; ++i)
        line += std::abs(s.u(i, j, k)) * s.u(i, j, k);
      sum += params_.alpha * f_centre_[j] * line * g_.dyc(j);
    }
  return Comm(comm).sum(sum) / (static_cast<double>(g_.nx) * g_.nz);
}

} // namespace salto
