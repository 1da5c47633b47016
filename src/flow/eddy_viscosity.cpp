#include "flow/eddy_viscosity.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"
#include "flow/germano_identity.hpp"

namespace salto {

EddyViscosity::EddyViscosity(const ChannelGrid& g, SgsParams params)
    : g_(g), params_(params), nu_t_(g.nx, g.ny, g.nz_local), s12_(g.nx, g.ny, g.nz_local),
      s13_(g.nx, g.ny, g.nz_local), s23_(g.nx, g.ny, g.nz_local) {
  if (params.model == SgsModel::Dynamic) {
    dyn_ = std::make_unique<DynamicWork>();
    for (Field3& f : dyn_->u)
      f = Field3(g.nx, g.ny, g.nz_local);
    for (Field3& f : dyn_->s)
      f = Field3(g.nx, g.ny, g.nz_local);
  }
}

void EddyViscosity::update(const FlowState& s, double nu, double u_tau, MPI_Comm comm,
                           const XzStrain* xz) {
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  // Without the dynamic model nu_t is final row by row, so the edge stresses
  // are made in the same sweep, while the strain they scale is in cache: an
  // edge as soon as nu_t of its four cells is known and no cell still to come
  // reads its strain (cells read the edges at j, j + 1 and k, k + 1). The
  // edges on the slab's z faces need the neighbours' nu_t: after the halo.
  const bool fused = params_.model != SgsModel::Dynamic;
  double max_rate = 0.0;
  // The edge strain a plane of cells reads (edge planes k and k + 1), made
  // one plane ahead of it, so it is still in cache when read.
  edge_strain_plane(s, xz, 0);
  for (int k = 0; k < nzl; ++k) {
    edge_strain_plane(s, xz, k + 1);
    for (int j = 0; j < ny; ++j) {
      double* nt = nu_t_.data() + s.u.index(0, j, k);
      switch (params_.model) {
      case SgsModel::Smagorinsky:
        smagorinsky_row(s, j, k, damped_length2(j, nu, u_tau), nt, xz);
        break;
      case SgsModel::Wale:
        wale_row(s, j, k, nt, xz);
        break;
      case SgsModel::Dynamic:
        smagorinsky_row(s, j, k, 1.0, nt, xz);
        break; // |S|; C Delta^2 below
      }
      max_rate = std::max(max_rate, *std::max_element(nt, nt + nx) * diffusion_rate(j));
      if (!fused) continue;
      nt[-1] = nt[nx - 1]; // the periodic copies exchange_halo makes too
      nt[nx] = nt[0];
      edge_stress_row(s, j, k, {true, k > 0, k > 0});
      if (j == ny - 1) edge_stress_row(s, ny, k, {true, false, k > 0}); // the wall's edges
    }
  }
  // The dynamic coefficient rescales nu_t: its bound is taken again afterwards.
  if (params_.model == SgsModel::Dynamic) {
    apply_dynamic_coefficient(s, comm);
    max_rate = largest_diffusion_rate();
  }
  max_rate_ = max_rate;
  exchange_halo(nu_t_, comm);
  if (!fused) return edge_stresses(s);
  for (const int k : {0, nzl})
    for (int j = 0; j <= ny; ++j)
      edge_stress_row(s, j, k, {false, j < ny, true});
}

void EddyViscosity::edge_strain_plane(const FlowState& s, const XzStrain* xz, int k) {
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  const double hx = 0.5 / g_.dx, hz = 0.5 / g_.dz;
  const std::ptrdiff_t sy = s.u.stride_y(), sz = s.u.stride_z();
  // s12 at (x face i, y face j, z_c k), j = 0..ny; s13 at (x face i, y_c j,
  // z face k), k = 0..nzl; s23 at (x_c i, y face j, z face k).
  for (int j = 0; j <= ny; ++j) {
    const double idyf = 0.5 / g_.dyf(j);
    const auto o = s.u.index(0, j, k);
    const double* u = s.u.data() + o;
    const double* v = s.v.data() + o;
    const double* w = s.w.data() + o;
    double* e12 = s12_.data() + o;
    double* e13 = s13_.data() + o;
    double* e23 = s23_.data() + o;
    if (xz) {
      const double* dvdx = xz->dvdx.data() + o;
      const double* dudz = xz->dudz.data() + o;
      const double* dwdx = xz->dwdx.data() + o;
      const double* dvdz = xz->dvdz.data() + o;
      if (k < nzl)
        for (int i = 0; i <= nx; ++i)
          e12[i] = (u[i] - u[i - sy]) * idyf + 0.5 * dvdx[i];
      if (j < ny)
        for (int i = 0; i <= nx; ++i)
          e13[i] = 0.5 * (dudz[i] + dwdx[i]);
      for (int i = 0; i <= nx; ++i)
        e23[i] = 0.5 * dvdz[i] + (w[i] - w[i - sy]) * idyf;
      continue;
    }
    if (k < nzl)
      for (int i = 0; i <= nx; ++i)
        e12[i] = (u[i] - u[i - sy]) * idyf + (v[i] - v[i - 1]) * hx;
    if (j < ny)
      for (int i = 0; i <= nx; ++i)
        e13[i] = (u[i] - u[i - sz]) * hz + (w[i] - w[i - 1]) * hx;
    for (int i = 0; i <= nx; ++i)
      e23[i] = (v[i] - v[i - sz]) * hz + (w[i] - w[i - sy]) * idyf;
  }
}

double EddyViscosity::damped_length2(int j, double nu, double u_tau) const {
  const double wall_distance = std::min(g_.yc(j), 2.0 - g_.yc(j));
  const double y_plus = wall_distance * u_tau / nu;
  const double damping = 1.0 - std::exp(-y_plus / params_.a_plus);
  const double delta = std::cbrt(g_.dx * g_.dyc(j) * g_.dz);
  return std::pow(params_.cs * delta * damping, 2);
}

void EddyViscosity::smagorinsky_row(const FlowState& s, int j, int k, double length2,
                                    double* nu_t_row, const XzStrain* xz) {
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz, idyc = 1.0 / g_.dyc(j);
  const std::ptrdiff_t sy = s.u.stride_y(), sz = s.u.stride_z();
  const auto o = s.u.index(0, j, k);
  const double* u = s.u.data() + o;
  const double* v = s.v.data() + o;
  const double* w = s.w.data() + o;
  const double* e12 = s12_.data() + o;
  const double* e13 = s13_.data() + o;
  const double* e23 = s23_.data() + o;
  // One loop per case, so that the common one (fd2, no test filter) has no
  // branch inside and vectorises.
  const auto row = [&](auto high_order, auto dynamic) {
#pragma GCC ivdep
    for (int i = 0; i < g_.nx; ++i) {
      const double s11 = high_order ? xz->dudx.data()[o + i] : (u[i + 1] - u[i]) * idx;
      const double s22 = (v[i + sy] - v[i]) * idyc;
      const double s33 = high_order ? xz->dwdz.data()[o + i] : (w[i + sz] - w[i]) * idz;
      const double a12 = 0.25 * (e12[i] + e12[i + 1] + e12[i + sy] + e12[i + 1 + sy]);
      const double a13 = 0.25 * (e13[i] + e13[i + 1] + e13[i + sz] + e13[i + 1 + sz]);
      const double a23 = 0.25 * (e23[i] + e23[i + sy] + e23[i + sz] + e23[i + sy + sz]);
      const double s2 =
          s11 * s11 + s22 * s22 + s33 * s33 + 2.0 * (a12 * a12 + a13 * a13 + a23 * a23);
      nu_t_row[i] = length2 * std::sqrt(2.0 * s2);
      if constexpr (dynamic) { // the dynamic model's test filter needs the centred strain
        const double parts[6] = {s11, s22, s33, a12, a13, a23};
        for (int c = 0; c < 6; ++c)
          dyn_->s[c](i, j, k) = parts[c];
      }
    }
  };
  using yes = std::true_type;
  using no = std::false_type;
  if (dyn_)
    xz ? row(yes{}, yes{}) : row(no{}, yes{});
  else
    xz ? row(yes{}, no{}) : row(no{}, no{});
}

double EddyViscosity::diffusion_rate(int j) const {
  const double idx = 1.0 / g_.dx, idyc = 1.0 / g_.dyc(j), idz = 1.0 / g_.dz;
  return idx * idx + idyc * idyc + idz * idz;
}

double EddyViscosity::largest_diffusion_rate() const {
  double max_rate = 0.0;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j) {
      const double* nt = nu_t_.data() + nu_t_.index(0, j, k);
      max_rate = std::max(max_rate, *std::max_element(nt, nt + g_.nx) * diffusion_rate(j));
    }
  return max_rate;
}

void EddyViscosity::edge_stresses(const FlowState& s) {
  for (int k = 0; k <= g_.nz_local; ++k)
    for (int j = 0; j <= g_.ny; ++j)
      edge_stress_row(s, j, k, {k < g_.nz_local, j < g_.ny, true});
}

void EddyViscosity::edge_stress_row(const FlowState& s, int j, int k, EdgeSet edges) {
  const int nx = g_.nx, ny = g_.ny;
  const std::ptrdiff_t sy = s.u.stride_y(), sz = s.u.stride_z();
  // nu_t vanishes on the walls, so the stresses on wall edges are zero.
  const bool wall = (j == 0 || j == ny);
  const auto o = s.u.index(0, j, k);
  const double* n = nu_t_.data() + o;
  double* e12 = s12_.data() + o;
  double* e13 = s13_.data() + o;
  double* e23 = s23_.data() + o;
  // 2 nu_t at the edge: the average of the four cells around it, times two.
  if (edges.s12) {
    if (wall)
      for (int i = 0; i <= nx; ++i)
        e12[i] = 0.0;
    else
      for (int i = 0; i <= nx; ++i)
        e12[i] *= 0.5 * (n[i] + n[i - 1] + n[i - sy] + n[i - 1 - sy]);
  }
  if (edges.s13)
    for (int i = 0; i <= nx; ++i)
      e13[i] *= 0.5 * (n[i] + n[i - 1] + n[i - sz] + n[i - 1 - sz]);
  if (edges.s23) {
    if (wall)
      for (int i = 0; i <= nx; ++i)
        e23[i] = 0.0;
    else
      for (int i = 0; i <= nx; ++i)
        e23[i] *= 0.5 * (n[i] + n[i - sy] + n[i - sz] + n[i - sy - sz]);
  }
}

namespace {
// WALE's nu_t from the velocity gradient g[a][b] = du_a/dx_b at a centre.
double wale_viscosity(const double (&g)[3][3], double length2) {
  double g2[3][3]; // g_ik g_kj
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      g2[a][b] = g[a][0] * g[0][b] + g[a][1] * g[1][b] + g[a][2] * g[2][b];
  const double trace = (g2[0][0] + g2[1][1] + g2[2][2]) / 3.0;
  double sd2 = 0.0, ss = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double sd = 0.5 * (g2[a][b] + g2[b][a]) - (a == b ? trace : 0.0);
      const double sab = 0.5 * (g[a][b] + g[b][a]);
      sd2 += sd * sd;
      ss += sab * sab;
    }
  // Powers through square roots: pow() would double the cost of the model.
  const double root_sd2 = std::sqrt(sd2);
  const double denominator = ss * ss * std::sqrt(ss) + sd2 * std::sqrt(root_sd2);
  return denominator > 0.0 ? length2 * sd2 * root_sd2 / denominator : 0.0;
}
} // namespace

void EddyViscosity::wale_row(const FlowState& s, int j, int k, double* nu_t_row,
                             const XzStrain* xz) const {
  const int nx = g_.nx;
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz, idyc = 1.0 / g_.dyc(j);
  // Centre-to-centre spacings below and above the cell (edges j and j + 1).
  const double idy_lo = 1.0 / g_.dyf(j), idy_hi = 1.0 / g_.dyf(j + 1);
  const double delta = std::cbrt(g_.dx * g_.dyc(j) * g_.dz);
  const double length2 = std::pow(params_.cw * delta, 2);
  const std::ptrdiff_t sy = s.u.stride_y(), sz = s.u.stride_z();
  const auto o = s.u.index(0, j, k);
  const double* u = s.u.data() + o;
  const double* v = s.v.data() + o;
  const double* w = s.w.data() + o;
  for (int i = 0; i < nx; ++i) {
    double g[3][3]; // g[a][b] = du_a/dx_b at the centre
    g[1][1] = (v[i + sy] - v[i]) * idyc;
    // Off-diagonal gradients on the four edges around the centre, averaged.
    g[0][1] = 0.25 * ((u[i] - u[i - sy] + u[i + 1] - u[i + 1 - sy]) * idy_lo +
                      (u[i + sy] - u[i] + u[i + 1 + sy] - u[i + 1]) * idy_hi);
    g[2][1] = 0.25 * ((w[i] - w[i - sy] + w[i + sz] - w[i + sz - sy]) * idy_lo +
                      (w[i + sy] - w[i] + w[i + sz + sy] - w[i + sz]) * idy_hi);
    if (xz) { // the x and z derivatives are the scheme's, on the same edges
      const auto edges = [&](const Field3& f, std::ptrdiff_t a, std::ptrdiff_t b) {
        const double* e = f.data() + o + i;
        return 0.25 * (e[0] + e[a] + e[b] + e[a + b]);
      };
      g[0][0] = xz->dudx.data()[o + i];
      g[2][2] = xz->dwdz.data()[o + i];
      g[1][0] = edges(xz->dvdx, 1, sy);
      g[0][2] = edges(xz->dudz, 1, sz);
      g[2][0] = edges(xz->dwdx, 1, sz);
      g[1][2] = edges(xz->dvdz, sy, sz);
    } else {
      g[0][0] = (u[i + 1] - u[i]) * idx;
      g[2][2] = (w[i + sz] - w[i]) * idz;
      g[1][0] = 0.25 * (v[i + 1] - v[i - 1] + v[i + 1 + sy] - v[i - 1 + sy]) * idx;
      g[0][2] = 0.25 *
                (u[i] - u[i - sz] + u[i + 1] - u[i + 1 - sz] + u[i + sz] - u[i] + u[i + 1 + sz] -
                 u[i + 1]) *
                idz;
      g[2][0] = 0.25 * (w[i + 1] - w[i - 1] + w[i + 1 + sz] - w[i - 1 + sz]) * idx;
      g[1][2] = 0.25 *
                (v[i] - v[i - sz] + v[i + sy] - v[i + sy - sz] + v[i + sz] - v[i] + v[i + sy + sz] -
                 v[i + sy]) *
                idz;
    }
    nu_t_row[i] = wale_viscosity(g, length2);
  }
}

void EddyViscosity::apply_dynamic_coefficient(const FlowState& s, MPI_Comm comm) {
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  DynamicWork& d = *dyn_;
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        d.u[0](i, j, k) = 0.5 * (s.u(i, j, k) + s.u(i + 1, j, k));
        d.u[1](i, j, k) = 0.5 * (s.v(i, j, k) + s.v(i, j + 1, k));
        d.u[2](i, j, k) = 0.5 * (s.w(i, j, k) + s.w(i, j, k + 1));
      }
  // The test filter reaches one cell in x and z.
  for (Field3& f : d.u)
    exchange_halo(f, comm);
  for (Field3& f : d.s)
    exchange_halo(f, comm);
  exchange_halo(nu_t_, comm); // |S|
  // (test width / grid width)^2: the [1/4 1/2 1/4] filter has the second
  // moment of a box sqrt(6) cells wide (Lund 1997), in x and z only.
  const double a2 = std::cbrt(36.0);
  std::vector<double> sums(2 * static_cast<std::size_t>(ny), 0.0); // <L M>, <M M> per row
  germano_plane_sums(g_, d.u, d.s, nu_t_, a2, sums);
  Comm(comm).sum_in_place(sums);
  coefficient_.assign(ny, 0.0);
  for (int j = 0; j < ny; ++j) {
    const double c = sums[2 * j + 1] > 0.0 ? sums[2 * j] / sums[2 * j + 1] : 0.0;
    coefficient_[j] = std::max(c, 0.0); // no backscatter: nu_t >= 0
  }
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j < ny; ++j) {
      const double scale = coefficient_[j] * std::pow(g_.dx * g_.dyc(j) * g_.dz, 2.0 / 3.0);
      for (int i = 0; i < nx; ++i)
        nu_t_(i, j, k) *= scale;
    }
}

void EddyViscosity::add_stress_divergence_row(const FlowState& s, int j, int k,
                                              MomentumRhs& rhs) const {
  const int nx = g_.nx;
  const double idx = 1.0 / g_.dx, idz = 1.0 / g_.dz;
  const std::ptrdiff_t sy = s.u.stride_y(), sz = s.u.stride_z();
  const double two_idx2 = 2.0 * idx * idx, two_idz2 = 2.0 * idz * idz;
  const double idyc = 1.0 / g_.dyc(j);
  const auto o = s.u.index(0, j, k);
  const double* u = s.u.data() + o;
  const double* v = s.v.data() + o;
  const double* w = s.w.data() + o;
  const double* n = nu_t_.data() + o;
  const double* e12 = s12_.data() + o;
  const double* e13 = s13_.data() + o;
  const double* e23 = s23_.data() + o;
  double* ru = rhs.u.data() + o;
  double* rv = rhs.v.data() + o;
  double* rw = rhs.w.data() + o;
  // Normal stresses 2 nu_t S_ii at the cell centres either side of each face.
  // The rows written (rhs) are not the rows read.
#pragma GCC ivdep
  for (int i = 0; i < nx; ++i) {
    const double t11 = n[i] * (u[i + 1] - u[i]), t11w = n[i - 1] * (u[i] - u[i - 1]);
    const double t33 = n[i] * (w[i + sz] - w[i]), t33b = n[i - sz] * (w[i] - w[i - sz]);
    ru[i] += (t11 - t11w) * two_idx2 + (e12[i + sy] - e12[i]) * idyc + (e13[i + sz] - e13[i]) * idz;
    rw[i] += (e13[i + 1] - e13[i]) * idx + (e23[i + sy] - e23[i]) * idyc + (t33 - t33b) * two_idz2;
  }
  if (j == 0) return;
  const double idyf = 1.0 / g_.dyf(j);
  const double c_hi = 2.0 / g_.dyc(j) * idyf, c_lo = 2.0 / g_.dyc(j - 1) * idyf;
#pragma GCC ivdep
  for (int i = 0; i < nx; ++i) {
    const double t22 = n[i] * (v[i + sy] - v[i]) * c_hi;
    const double t22s = n[i - sy] * (v[i] - v[i - sy]) * c_lo;
    rv[i] += (e12[i + 1] - e12[i]) * idx + (t22 - t22s) + (e23[i + sz] - e23[i]) * idz;
  }
}

} // namespace salto
