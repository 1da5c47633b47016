#include "flow/xz_terms.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/halo.hpp"
#include "flow/eddy_viscosity.hpp"
#include "flow/projection.hpp"
#include "flow/wall_normal_stencil.hpp"

namespace salto {

namespace {
std::vector<int> index_range(int start, int n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), start);
  return v;
}
} // namespace

XzStrain::XzStrain(const ChannelGrid& g)
    : dudx(g.nx, g.ny, g.nz_local), dwdz(g.nx, g.ny, g.nz_local), dvdx(g.nx, g.ny, g.nz_local),
      dudz(g.nx, g.ny, g.nz_local), dwdx(g.nx, g.ny, g.nz_local), dvdz(g.nx, g.ny, g.nz_local) {}

XzTerms::XzTerms(const ChannelGrid& g, XzScheme scheme, FftPoissonSolver& pressure, MPI_Comm comm)
    : g_(g), scheme_(scheme), pressure_(pressure), fft_(pressure.transform()), comm_(comm),
      ox_(scheme, g.nx, g.dx, index_range(fft_.kx_start(), fft_.nkx_local())),
      oz_(scheme, g.nz, g.dz, index_range(0, g.nz)), uc_(g.nx, g.ny, g.nz_local),
      uzf_(g.nx, g.ny, g.nz_local), vxf_(g.nx, g.ny, g.nz_local), vzf_(g.nx, g.ny, g.nz_local),
      wxf_(g.nx, g.ny, g.nz_local), wc_(g.nx, g.ny, g.nz_local), xx_(g.nx, g.ny, g.nz_local),
      xz_(g.nx, g.ny, g.nz_local), zz_(g.nx, g.ny, g.nz_local), xy_(g.nx, g.ny, g.nz_local),
      yz_(g.nx, g.ny, g.nz_local) {}

void XzTerms::to_physical(const Spectrum& in, const Ops& fx, const Ops& fz, Field3& out) {
  const int nz = g_.nz, na = fft_.nkx_local();
  const std::size_t plane_size = fft_.plane_size();
  fft_.inverse_from(
      [&](int j, std::complex<double>* plane) {
        const std::complex<double>* row = in.data() + j * plane_size;
        for (int a = 0; a < na; ++a) {
          const std::complex<double> cx = fx.empty() ? 1.0 : fx[a];
          const std::size_t o = static_cast<std::size_t>(a) * nz;
          if (fz.empty())
            for (int m = 0; m < nz; ++m)
              plane[o + m] = row[o + m] * cx;
          else
            for (int m = 0; m < nz; ++m)
              plane[o + m] = row[o + m] * (cx * fz[m]);
        }
      },
      out);
}

void XzTerms::truncate(Spectrum& s) const {
  if (!xz_scheme_traits(scheme_).two_thirds_rule) return;
  const int na = fft_.nkx_local();
  for (int j = 0; j < g_.ny; ++j)
    for (int a = 0; a < na; ++a) {
      const std::size_t o = (static_cast<std::size_t>(j) * na + a) * g_.nz;
      for (int m = 0; m < g_.nz; ++m)
        if (!oz_.kept[m] || !ox_.kept[a]) s[o + m] = 0.0;
    }
}

void XzTerms::transform_velocity(const FlowState& s, bool dealias) {
  fft_.forward(s.u, u_hat_);
  fft_.forward(s.v, v_hat_);
  fft_.forward(s.w, w_hat_);
  if (!dealias) return;
  truncate(u_hat_);
  truncate(v_hat_);
  truncate(w_hat_);
}

void XzTerms::strain_derivatives(XzStrain& out) {
  to_physical(u_hat_, ox_.d_to_centre, {}, out.dudx);
  to_physical(w_hat_, {}, oz_.d_to_centre, out.dwdz);
  to_physical(v_hat_, ox_.d_to_face, {}, out.dvdx);
  to_physical(u_hat_, {}, oz_.d_to_face, out.dudz);
  to_physical(w_hat_, ox_.d_to_face, {}, out.dwdx);
  to_physical(v_hat_, {}, oz_.d_to_face, out.dvdz);
  for (Field3* f : {&out.dudx, &out.dwdz, &out.dvdx, &out.dudz, &out.dwdx, &out.dvdz})
    exchange_halo(*f, comm_);
}

void XzTerms::flux_products(const FlowState& s, const EddyViscosity* sgs, const XzStrain* strain) {
  const int nx = g_.nx, ny = g_.ny;
  const bool stress = sgs && strain;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < ny; ++j) {
      const auto o = s.u.index(0, j, k);
      const auto oy = s.u.index(0, j - 1, k);
      const double a_lo = j > 0 ? 0.5 * g_.dyc(j - 1) / g_.dyf(j) : 0.0;
      const double a_hi = j > 0 ? 0.5 * g_.dyc(j) / g_.dyf(j) : 0.0;
      for (int i = 0; i < nx; ++i) {
        double t11 = 0.0, t33 = 0.0, t13 = 0.0, t12 = 0.0, t23 = 0.0;
        if (stress) {
          const double two_nu_t = 2.0 * sgs->nu_t().data()[o + i];
          t11 = two_nu_t * strain->dudx.data()[o + i];
          t33 = two_nu_t * strain->dwdz.data()[o + i];
          t13 = sgs->stress13().data()[o + i];
          t12 = sgs->stress12().data()[o + i];
          t23 = sgs->stress23().data()[o + i];
        }
        const double uc = uc_.data()[o + i], wc = wc_.data()[o + i];
        xx_.data()[o + i] = uc * uc - t11;
        zz_.data()[o + i] = wc * wc - t33;
        xz_.data()[o + i] = uzf_.data()[o + i] * wxf_.data()[o + i] - t13;
        if (j == 0) { // the bottom wall's face: v = 0 and no stress
          xy_.data()[o + i] = 0.0;
          yz_.data()[o + i] = 0.0;
          continue;
        }
        const double u_y = a_lo * s.u.data()[oy + i] + a_hi * s.u.data()[o + i];
        const double w_y = a_lo * s.w.data()[oy + i] + a_hi * s.w.data()[o + i];
        xy_.data()[o + i] = u_y * vxf_.data()[o + i] - t12;
        yz_.data()[o + i] = w_y * vzf_.data()[o + i] - t23;
      }
    }
}

void XzTerms::add_wall_normal_terms(const FlowState& s, double nu, bool include_y_diffusion,
                                    const EddyViscosity* sgs, MomentumRhs& out) const {
  const int nx = g_.nx, ny = g_.ny;
  const double ydiff = include_y_diffusion ? nu : 0.0;
  const std::ptrdiff_t sy = s.u.stride_y();
  std::vector<double> flux_u(static_cast<std::size_t>(nx)), flux_w(flux_u.size());
  for (int k = 0; k < g_.nz_local; ++k) {
    // Fluxes through the bottom y face of the u and w cells of row j, carried
    // up the rows; zero on the walls, where v and nu_t vanish.
    std::fill(flux_u.begin(), flux_u.end(), 0.0);
    std::fill(flux_w.begin(), flux_w.end(), 0.0);
    for (int j = 0; j < ny; ++j) {
      const auto o = s.u.index(0, j, k);
      const double *u = s.u.data() + o, *v = s.v.data() + o, *w = s.w.data() + o;
      const double *vx = vxf_.data() + o + sy, *vz = vzf_.data() + o + sy; // face j + 1
      const double* t12 = sgs ? sgs->stress12().data() + o + sy : nullptr;
      const double* t23 = sgs ? sgs->stress23().data() + o + sy : nullptr;
      double *ru = out.u.data() + o, *rv = out.v.data() + o, *rw = out.w.data() + o;
      const double idyc = 1.0 / g_.dyc(j);
      const double yn = wall_normal::centre_north(g_, j, ydiff),
                   ys = wall_normal::centre_south(g_, j, ydiff);
      const bool top = (j == ny - 1);
      for (int i = 0; i < nx; ++i) {
        const double fu =
            top ? 0.0 : wall_normal::centre_flux(u[i], u[i + sy], vx[i]) - (t12 ? t12[i] : 0.0);
        const double fw =
            top ? 0.0 : wall_normal::centre_flux(w[i], w[i + sy], vz[i]) - (t23 ? t23[i] : 0.0);
        ru[i] += -(fu - flux_u[i]) * idyc + yn * (u[i + sy] - u[i]) - ys * (u[i] - u[i - sy]);
        rw[i] += -(fw - flux_w[i]) * idyc + yn * (w[i + sy] - w[i]) - ys * (w[i] - w[i - sy]);
        flux_u[i] = fu;
        flux_w[i] = fw;
      }
      if (j == 0) {
        std::fill(rv, rv + nx, 0.0); // v on the bottom wall is not an unknown
        continue;
      }
      const double idyf = 1.0 / g_.dyf(j);
      const double vnorth = wall_normal::face_north(g_, j, ydiff),
                   vsouth = wall_normal::face_south(g_, j, ydiff);
      const double c_hi = 2.0 / g_.dyc(j), c_lo = 2.0 / g_.dyc(j - 1);
      const double* n = sgs ? sgs->nu_t().data() + o : nullptr;
      for (int i = 0; i < nx; ++i) {
        const double v0 = v[i], vn = v[i + sy], vs = v[i - sy];
        const double fn = wall_normal::face_flux(v0, vn), fs = wall_normal::face_flux(vs, v0);
        const double t22 = n ? n[i] * (vn - v0) * c_hi - n[i - sy] * (v0 - vs) * c_lo : 0.0;
        rv[i] += -(fn - fs - t22) * idyf + vnorth * (vn - v0) - vsouth * (v0 - vs);
      }
    }
  }
}

void XzTerms::convection_and_diffusion(const FlowState& s, double nu, bool include_y_diffusion,
                                       const EddyViscosity* sgs, const XzStrain* strain,
                                       MomentumRhs& out) {
  to_physical(u_hat_, ox_.to_centre, {}, uc_);
  to_physical(u_hat_, {}, oz_.to_face, uzf_);
  to_physical(v_hat_, ox_.to_face, {}, vxf_);
  to_physical(v_hat_, {}, oz_.to_face, vzf_);
  to_physical(w_hat_, ox_.to_face, {}, wxf_);
  to_physical(w_hat_, {}, oz_.to_centre, wc_);
  flux_products(s, sgs, strain);
  // Each component's x-z terms summed in Fourier space, one inverse transform each.
  Spectrum &xx = xx_hat_, &xz = xz_hat_, &zz = zz_hat_, &xy = xy_hat_, &yz = yz_hat_;
  fft_.forward(xx_, xx);
  fft_.forward(xz_, xz);
  fft_.forward(zz_, zz);
  fft_.forward(xy_, xy);
  fft_.forward(yz_, yz);
  const int nz = g_.nz, na = fft_.nkx_local();
  const std::size_t plane_size = fft_.plane_size();
  auto combine = [&](auto term, Field3& target) {
    fft_.inverse_from(
        [&](int j, std::complex<double>* plane) {
          for (int a = 0; a < na; ++a) {
            const std::size_t o = static_cast<std::size_t>(a) * nz;
            const std::size_t q = j * plane_size + o;
            for (int m = 0; m < nz; ++m)
              plane[o + m] = term(m, a, q + m);
          }
        },
        target);
  };
  auto lap = [&](int m, int a) { return nu * (ox_.second[a] + oz_.second[m]); };
  combine(
      [&](int m, int a, std::size_t q) {
        return lap(m, a) * u_hat_[q] - ox_.d_to_face[a] * xx[q] - oz_.d_to_centre[m] * xz[q];
      },
      out.u);
  combine(
      [&](int m, int a, std::size_t q) {
        return lap(m, a) * v_hat_[q] - ox_.d_to_centre[a] * xy[q] - oz_.d_to_centre[m] * yz[q];
      },
      out.v);
  combine(
      [&](int m, int a, std::size_t q) {
        return lap(m, a) * w_hat_[q] - ox_.d_to_centre[a] * xz[q] - oz_.d_to_face[m] * zz[q];
      },
      out.w);
  add_wall_normal_terms(s, nu, include_y_diffusion, sgs && strain ? sgs : nullptr, out);
}

void XzTerms::divergence_spectrum(double scale, Spectrum& out) const {
  const int ny = g_.ny, na = fft_.nkx_local();
  const std::size_t plane_size = fft_.plane_size();
  out.resize(u_hat_.size());
  for (int j = 0; j < ny; ++j)
    for (int a = 0; a < na; ++a) {
      const std::size_t o = j * plane_size + static_cast<std::size_t>(a) * g_.nz;
      const double idy = scale / g_.dyc(j);
      for (int m = 0; m < g_.nz; ++m) {
        // v on the top wall (face ny) is zero.
        const std::complex<double> v_top = j + 1 < ny ? v_hat_[o + plane_size + m] : 0.0;
        out[o + m] =
            scale * (ox_.d_to_centre[a] * u_hat_[o + m] + oz_.d_to_centre[m] * w_hat_[o + m]) +
            idy * (v_top - v_hat_[o + m]);
      }
    }
}

void XzTerms::shift_mean_u(double shift) {
  if (fft_.kx_start() != 0 || fft_.nkx_local() == 0) return;
  for (int j = 0; j < g_.ny; ++j)
    u_hat_[j * fft_.plane_size()] += shift * g_.nx * g_.nz; // kx = 0, m = 0
}

void XzTerms::project(double dt, FlowState& s, bool write_pressure) {
  transform_velocity(s);
  Spectrum& phi = phi_hat_;
  divergence_spectrum(1.0 / dt, phi);
  pressure_.solve_spectrum(phi);
  const int na = fft_.nkx_local();
  const std::size_t plane_size = fft_.plane_size();
  for (int j = 0; j < g_.ny; ++j)
    for (int a = 0; a < na; ++a) {
      const std::size_t o = j * plane_size + static_cast<std::size_t>(a) * g_.nz;
      const double cy = j > 0 ? dt / g_.dyf(j) : 0.0;
      for (int m = 0; m < g_.nz; ++m) {
        u_hat_[o + m] -= dt * ox_.d_to_face[a] * phi[o + m];
        w_hat_[o + m] -= dt * oz_.d_to_face[m] * phi[o + m];
        if (j > 0) v_hat_[o + m] -= cy * (phi[o + m] - phi[o - plane_size + m]);
      }
    }
  truncate(u_hat_);
  truncate(v_hat_);
  truncate(w_hat_);
  truncate(phi);
  fft_.inverse(u_hat_, s.u);
  fft_.inverse(v_hat_, s.v);
  fft_.inverse(w_hat_, s.w);
  if (write_pressure) fft_.inverse(phi, s.p);
}

double XzTerms::max_divergence(const FlowState& s) {
  transform_velocity(s, false);
  Spectrum div;
  divergence_spectrum(1.0, div);
  fft_.inverse(div, uc_);
  return max_abs_interior(g_, uc_, comm_);
}

} // namespace salto
