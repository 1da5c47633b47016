#include "flow/smagorinsky.hpp"

#include <algorithm>
#include <cmath>

#include "core/halo.hpp"

namespace salto {

Smagorinsky::Smagorinsky(const ChannelGrid& g, SmagorinskyParams params)
    : g_(g), params_(params), nu_t_(g.nx, g.ny, g.nz_local), s12_(g.nx, g.ny, g.nz_local),
      s13_(g.nx, g.ny, g.nz_local), s23_(g.nx, g.ny, g.nz_local) {}

void Smagorinsky::update(const FlowState& s, double nu, double u_tau, MPI_Comm comm) {
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz;
  // Edge strain rates. s12 at (x face i, y face j, z_c k), j = 0..ny;
  // s13 at (x face i, y_c j, z face k), k = 0..nzl; s23 at (x_c i, y face j, z face k).
  for (int k = 0; k <= nzl; ++k)
    for (int j = 0; j <= ny; ++j) {
      const double idyf = 1.0 / g_.dyf(j);
      for (int i = 0; i <= nx; ++i) {
        if (k < nzl)
          s12_(i, j, k) = 0.5 * ((s.u(i, j, k) - s.u(i, j - 1, k)) * idyf +
                                 (s.v(i, j, k) - s.v(i - 1, j, k)) * idx);
        if (j < ny)
          s13_(i, j, k) = 0.5 * ((s.u(i, j, k) - s.u(i, j, k - 1)) * idz +
                                 (s.w(i, j, k) - s.w(i - 1, j, k)) * idx);
        s23_(i, j, k) = 0.5 * ((s.v(i, j, k) - s.v(i, j, k - 1)) * idz +
                               (s.w(i, j, k) - s.w(i, j - 1, k)) * idyf);
      }
    }
  max_rate_ = 0.0;
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double idyc = 1.0 / g_.dyc(j);
      const double wall_distance = std::min(g_.yc(j), 2.0 - g_.yc(j));
      const double y_plus = wall_distance * u_tau / nu;
      const double damping = 1.0 - std::exp(-y_plus / params_.a_plus);
      const double delta = std::cbrt(g_.dx * g_.dyc(j) * g_.dz);
      const double length2 = std::pow(params_.cs * delta * damping, 2);
      const double rate = idx * idx + idyc * idyc + idz * idz;
      for (int i = 0; i < nx; ++i) {
        const double s11 = (s.u(i + 1, j, k) - s.u(i, j, k)) * idx;
        const double s22 = (s.v(i, j + 1, k) - s.v(i, j, k)) * idyc;
        const double s33 = (s.w(i, j, k + 1) - s.w(i, j, k)) * idz;
        const double a12 = 0.25 * (s12_(i, j, k) + s12_(i + 1, j, k) + s12_(i, j + 1, k) +
                                   s12_(i + 1, j + 1, k));
        const double a13 = 0.25 * (s13_(i, j, k) + s13_(i + 1, j, k) + s13_(i, j, k + 1) +
                                   s13_(i + 1, j, k + 1));
        const double a23 = 0.25 * (s23_(i, j, k) + s23_(i, j + 1, k) + s23_(i, j, k + 1) +
                                   s23_(i, j + 1, k + 1));
        const double s2 = s11 * s11 + s22 * s22 + s33 * s33 + 2.0 * (a12 * a12 + a13 * a13 + a23 * a23);
        const double nt = length2 * std::sqrt(2.0 * s2);
        nu_t_(i, j, k) = nt;
        max_rate_ = std::max(max_rate_, nt * rate);
      }
    }
  // nu_t vanishes on the walls, so the stresses on wall edges are zero.
  exchange_halo(nu_t_, comm);
  for (int k = 0; k <= nzl; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const bool wall = (j == 0 || j == ny);
        if (k < nzl) {
          const double nt = wall ? 0.0
                                 : 0.25 * (nu_t_(i, j, k) + nu_t_(i - 1, j, k) +
                                           nu_t_(i, j - 1, k) + nu_t_(i - 1, j - 1, k));
          s12_(i, j, k) *= 2.0 * nt;
        }
        if (j < ny) {
          const double nt = 0.25 * (nu_t_(i, j, k) + nu_t_(i - 1, j, k) + nu_t_(i, j, k - 1) +
                                    nu_t_(i - 1, j, k - 1));
          s13_(i, j, k) *= 2.0 * nt;
        }
        const double nt = wall ? 0.0
                               : 0.25 * (nu_t_(i, j, k) + nu_t_(i, j - 1, k) +
                                         nu_t_(i, j, k - 1) + nu_t_(i, j - 1, k - 1));
        s23_(i, j, k) *= 2.0 * nt;
      }
}

void Smagorinsky::add_stress_divergence(const FlowState& s, MomentumRhs& rhs) const {
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz;
  // Normal stresses 2 nu_t S_ii at cell centres, computed where needed.
  auto t11 = [&](int i, int j, int k) {
    return 2.0 * nu_t_(i, j, k) * (s.u(i + 1, j, k) - s.u(i, j, k)) * idx;
  };
  auto t22 = [&](int i, int j, int k) {
    return 2.0 * nu_t_(i, j, k) * (s.v(i, j + 1, k) - s.v(i, j, k)) / g_.dyc(j);
  };
  auto t33 = [&](int i, int j, int k) {
    return 2.0 * nu_t_(i, j, k) * (s.w(i, j, k + 1) - s.w(i, j, k)) * idz;
  };
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double idyc = 1.0 / g_.dyc(j);
      for (int i = 0; i < nx; ++i) {
        rhs.u(i, j, k) += (t11(i, j, k) - t11(i - 1, j, k)) * idx +
                          (s12_(i, j + 1, k) - s12_(i, j, k)) * idyc +
                          (s13_(i, j, k + 1) - s13_(i, j, k)) * idz;
        rhs.w(i, j, k) += (s13_(i + 1, j, k) - s13_(i, j, k)) * idx +
                          (s23_(i, j + 1, k) - s23_(i, j, k)) * idyc +
                          (t33(i, j, k) - t33(i, j, k - 1)) * idz;
        if (j > 0)
          rhs.v(i, j, k) += (s12_(i + 1, j, k) - s12_(i, j, k)) * idx +
                            (t22(i, j, k) - t22(i, j - 1, k)) / g_.dyf(j) +
                            (s23_(i, j, k + 1) - s23_(i, j, k)) * idz;
      }
    }
}

} // namespace salto
