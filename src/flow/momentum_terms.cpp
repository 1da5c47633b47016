#include "flow/momentum_terms.hpp"

#include <algorithm>
#include <vector>

#include "flow/eddy_viscosity.hpp"
#include "flow/roughness_forcing.hpp"
#include "flow/wall_normal_stencil.hpp"

namespace salto {

namespace {

// The row (j, k) of the velocity and of the right-hand sides, with the
// spacings every momentum row reads.
struct MomentumRow {
  std::ptrdiff_t sy, sz;
  double idx, idz, nu_dx2, nu_dz2;
  const double *u, *v, *w;
  double *ru, *rv, *rw;

  MomentumRow(const ChannelGrid& g, const FlowState& s, double nu, int j, int k, MomentumRhs& out) {
    sy = s.u.stride_y(), sz = s.u.stride_z();
    idx = 1.0 / g.dx, idz = 1.0 / g.dz;
    nu_dx2 = nu * idx * idx, nu_dz2 = nu * idz * idz;
    const std::ptrdiff_t o = s.u.index(0, j, k);
    u = s.u.data() + o, v = s.v.data() + o, w = s.w.data() + o;
    ru = out.u.data() + o, rv = out.v.data() + o, rw = out.w.data() + o;
  }
  // nu times the Laplacian at node i of q, the wall-normal part with the
  // coefficients (nu or 0 over the spacings) towards the rows above and below.
  [[nodiscard]] double diffusion(const double* q, int i, double north, double south) const {
    return nu_dx2 * (q[i + 1] - 2.0 * q[i] + q[i - 1]) +
           nu_dz2 * (q[i + sz] - 2.0 * q[i] + q[i - sz]) + north * (q[i + sy] - q[i]) -
           south * (q[i] - q[i - sy]);
  }
};

// u and w momentum at the cell-centre height y_c(j).
void u_and_w_terms(const ChannelGrid& g, const MomentumRow& r, double ydiff, int j) {
  const std::ptrdiff_t sy = r.sy, sz = r.sz;
  const double idx = r.idx, idz = r.idz, idyc = 1.0 / g.dyc(j);
  const double* u = r.u;
  const double* v = r.v;
  const double* w = r.w;
  double* ru = r.ru;
  double* rw = r.rw;
  const double yn = wall_normal::centre_north(g, j, ydiff),
               ys = wall_normal::centre_south(g, j, ydiff);
  // The rows written are not the rows read: no dependence to check.
#pragma GCC ivdep
  for (int i = 0; i < g.nx; ++i) {
    // u at (x face i, y_c j, z_c k)
    const double ue = 0.5 * (u[i + 1] + u[i]), uw = 0.5 * (u[i] + u[i - 1]);
    const double vn = 0.5 * (v[i + sy] + v[i - 1 + sy]), vs = 0.5 * (v[i] + v[i - 1]);
    const double wt = 0.5 * (w[i + sz] + w[i - 1 + sz]), wb = 0.5 * (w[i] + w[i - 1]);
    const double ut = 0.5 * (u[i + sz] + u[i]), ub = 0.5 * (u[i] + u[i - sz]);
    const double fn = wall_normal::centre_flux(u[i], u[i + sy], vn);
    const double fs = wall_normal::centre_flux(u[i - sy], u[i], vs);
    const double conv_u = (ue * ue - uw * uw) * idx + (fn - fs) * idyc + (wt * ut - wb * ub) * idz;
    ru[i] = r.diffusion(u, i, yn, ys) - conv_u;
    // w at (x_c i, y_c j, z face k)
    const double we = 0.5 * (w[i + 1] + w[i]), ww = 0.5 * (w[i] + w[i - 1]);
    const double ue2 = 0.5 * (u[i + 1] + u[i + 1 - sz]), uw2 = 0.5 * (u[i] + u[i - sz]);
    const double vn2 = 0.5 * (v[i + sy] + v[i + sy - sz]), vs2 = 0.5 * (v[i] + v[i - sz]);
    const double wt2 = 0.5 * (w[i + sz] + w[i]), wb2 = 0.5 * (w[i] + w[i - sz]);
    const double gn = wall_normal::centre_flux(w[i], w[i + sy], vn2);
    const double gs = wall_normal::centre_flux(w[i - sy], w[i], vs2);
    const double conv_w =
        (ue2 * we - uw2 * ww) * idx + (gn - gs) * idyc + (wt2 * wt2 - wb2 * wb2) * idz;
    rw[i] = r.diffusion(w, i, yn, ys) - conv_w;
  }
}

// v momentum at the face y_f(j), between cells j-1 and j (j > 0).
void v_terms(const ChannelGrid& g, const MomentumRow& r, double ydiff, int j) {
  const std::ptrdiff_t sy = r.sy, sz = r.sz;
  const double idx = r.idx, idz = r.idz, idyf = 1.0 / g.dyf(j);
  const double* u = r.u;
  const double* v = r.v;
  const double* w = r.w;
  double* rv = r.rv;
  const double a_lo = g.dyc(j - 1) * 0.5 * idyf, a_hi = g.dyc(j) * 0.5 * idyf;
  const double vnorth = wall_normal::face_north(g, j, ydiff),
               vsouth = wall_normal::face_south(g, j, ydiff);
#pragma GCC ivdep
  for (int i = 0; i < g.nx; ++i) {
    const double fe = (a_lo * u[i + 1 - sy] + a_hi * u[i + 1]) * 0.5 * (v[i + 1] + v[i]);
    const double fw = (a_lo * u[i - sy] + a_hi * u[i]) * 0.5 * (v[i] + v[i - 1]);
    const double fn = wall_normal::face_flux(v[i], v[i + sy]);
    const double fs = wall_normal::face_flux(v[i - sy], v[i]);
    const double ft = (a_lo * w[i + sz - sy] + a_hi * w[i + sz]) * 0.5 * (v[i + sz] + v[i]);
    const double fb = (a_lo * w[i - sy] + a_hi * w[i]) * 0.5 * (v[i] + v[i - sz]);
    const double conv_v = (fe - fw) * idx + (fn - fs) * idyf + (ft - fb) * idz;
    rv[i] = r.diffusion(v, i, vnorth, vsouth) - conv_v;
  }
}

} // namespace

void explicit_terms_row(const ChannelGrid& g, const FlowState& s, double nu,
                        bool include_y_diffusion, int j, int k, MomentumRhs& out) {
  const MomentumRow row(g, s, nu, j, k, out);
  const double ydiff = include_y_diffusion ? nu : 0.0;
  u_and_w_terms(g, row, ydiff, j);
  if (j == 0) {
    for (int i = 0; i < g.nx; ++i)
      row.rv[i] = 0.0; // v on the bottom wall is not an unknown
    return;
  }
  v_terms(g, row, ydiff, j);
}

void convection_and_diffusion(const ChannelGrid& g, const FlowState& s, double nu,
                              bool include_y_diffusion, MomentumRhs& out,
                              const EddyViscosity* sgs) {
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j) {
      explicit_terms_row(g, s, nu, include_y_diffusion, j, k, out);
      // While the row is in cache.
      if (sgs) sgs->add_stress_divergence_row(s, j, k, out);
    }
}

namespace {
// gamma N + zeta N_prev + drive + a d2q/dy2 at one node, the wall-normal second
// difference from the old values below, at and above it (yn, ys: a over the
// spacings). One expression for the in-place and the fused update, so both give
// the same bits.
inline double rk_increment(const RkUpdate& c, double n, double n_prev, double drive, double yn,
                           double ys, double above, double q, double below) {
  return c.gamma * n + c.zeta * n_prev + drive + yn * (above - q) - ys * (q - below);
}
} // namespace

void rk_explicit_update(const ChannelGrid& g, const RkUpdate& c, const MomentumRhs& n_now,
                        const MomentumRhs& n_old, FlowState& s) {
  const int nx = g.nx, ny = g.ny;
  const std::ptrdiff_t sy = s.u.stride_y();
  // Rows are updated from the top down; the old values of the row above,
  // needed by the wall-normal second difference, are kept in a line buffer.
  std::vector<double> old_u(nx), old_v(nx), old_w(nx);
  const double a = c.explicit_y_diffusion;
  for (int k = 0; k < g.nz_local; ++k) {
    for (int j = ny - 1; j >= 0; --j) {
      const auto o = s.u.index(0, j, k);
      double* u = s.u.data() + o;
      double* v = s.v.data() + o;
      double* w = s.w.data() + o;
      const double *nu_ = n_now.u.data() + o, *nv = n_now.v.data() + o, *nw = n_now.w.data() + o;
      const double *pu = n_old.u.data() + o, *pv = n_old.v.data() + o, *pw = n_old.w.data() + o;
      const bool top_row = (j == ny - 1);
      // Above the top row is the wall ghost (u, w) or the wall face (v): never updated.
      const double* au = top_row ? u + sy : old_u.data();
      const double* aw = top_row ? w + sy : old_w.data();
      const double* av = top_row ? v + sy : old_v.data();
      const double yn = wall_normal::centre_north(g, j, a), ys = wall_normal::centre_south(g, j, a);
      for (int i = 0; i < nx; ++i) {
        const double uo = u[i], wo = w[i];
        const double du = rk_increment(c, nu_[i], pu[i], c.drive, yn, ys, au[i], uo, u[i - sy]);
        const double dw = rk_increment(c, nw[i], pw[i], 0.0, yn, ys, aw[i], wo, w[i - sy]);
        old_u[i] = uo;
        old_w[i] = wo;
        u[i] = uo + c.dt * du;
        w[i] = wo + c.dt * dw;
      }
      if (j == 0) continue;
      const double vn = wall_normal::face_north(g, j, a), vs = wall_normal::face_south(g, j, a);
      for (int i = 0; i < nx; ++i) {
        const double vo = v[i];
        const double dv = rk_increment(c, nv[i], pv[i], 0.0, vn, vs, av[i], vo, v[i - sy]);
        old_v[i] = vo;
        v[i] = vo + c.dt * dv;
      }
    }
  }
}

void fused_explicit_substep(const ChannelGrid& g, const FlowState& s, const ExplicitTerms& terms,
                            const RkUpdate& c, MomentumRhs& n, MomentumRhs& next) {
  const int nx = g.nx, ny = g.ny;
  const std::ptrdiff_t sy = s.u.stride_y();
  const double a = c.explicit_y_diffusion;
  // This row's N_prev, kept while its N overwrites it in place.
  std::vector<double> prev_u(nx), prev_v(nx), prev_w(nx);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < ny; ++j) {
      const auto o = s.u.index(0, j, k);
      std::copy_n(n.u.data() + o, nx, prev_u.begin());
      std::copy_n(n.w.data() + o, nx, prev_w.begin());
      std::copy_n(n.v.data() + o, nx, prev_v.begin());
      explicit_terms_row(g, s, terms.nu, terms.include_y_diffusion, j, k, n);
      if (terms.sgs) terms.sgs->add_stress_divergence_row(s, j, k, n);
      if (terms.roughness) terms.roughness->add_row(s, j, k, n);
      const double* u = s.u.data() + o;
      const double* v = s.v.data() + o;
      const double* w = s.w.data() + o;
      const double *n_u = n.u.data() + o, *n_v = n.v.data() + o, *n_w = n.w.data() + o;
      double *u_next = next.u.data() + o, *v_next = next.v.data() + o, *w_next = next.w.data() + o;
      const double yn = wall_normal::centre_north(g, j, a), ys = wall_normal::centre_south(g, j, a);
#pragma GCC ivdep
      for (int i = 0; i < nx; ++i) {
        u_next[i] = u[i] + c.dt * rk_increment(c, n_u[i], prev_u[i], c.drive, yn, ys, u[i + sy],
                                               u[i], u[i - sy]);
        w_next[i] = w[i] + c.dt * rk_increment(c, n_w[i], prev_w[i], 0.0, yn, ys, w[i + sy], w[i],
                                               w[i - sy]);
      }
      if (j == 0) {
        std::copy_n(v, nx, v_next); // the bottom wall's v, not an unknown
        continue;
      }
      const double vn = wall_normal::face_north(g, j, a), vs = wall_normal::face_south(g, j, a);
#pragma GCC ivdep
      for (int i = 0; i < nx; ++i)
        v_next[i] = v[i] + c.dt * rk_increment(c, n_v[i], prev_v[i], 0.0, vn, vs, v[i + sy], v[i],
                                               v[i - sy]);
    }
}

} // namespace salto
