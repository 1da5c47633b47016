#include "flow/germano_identity.hpp"

#include <cmath>

namespace salto {

namespace {

constexpr int kPair[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
constexpr double kWeight[6] = {1, 1, 1, 2, 2, 2}; // off-diagonals count twice in L:M
// The filtered quantities, in this order: u_i (3), u_a u_b (6), S_c (6), |S| S_c (6).
constexpr int kQuantities = 21;
constexpr int kUu = 3, kS = 9, kMagS = 15;

// [1/4 1/2 1/4] along a row: f[i] from r[i - 1], r[i], r[i + 1], i = 0..nx-1.
void filter_x(const double* __restrict r, int nx, double* __restrict f) {
  for (int i = 0; i < nx; ++i)
    f[i] = 0.25 * r[i - 1] + 0.5 * r[i] + 0.25 * r[i + 1];
}

// The 21 quantities of row (j, k) filtered along x into out[q nx + i]; the
// products (u_a u_b, |S| S_c) formed first in raw, i = -1..nx.
void x_filtered_row(const std::array<Field3, 3>& u, const std::array<Field3, 6>& s,
                    const Field3& mag, int nx, int j, int k, std::vector<double>& raw,
                    double* out) {
  const std::size_t w = static_cast<std::size_t>(nx) + 2;
  const std::ptrdiff_t o = mag.index(0, j, k);
  const auto row = [&](int q) { return out + static_cast<std::size_t>(q) * nx; };
  for (int c = 0; c < 3; ++c)
    filter_x(u[c].data() + o, nx, row(c));
  for (int c = 0; c < 6; ++c)
    filter_x(s[c].data() + o, nx, row(kS + c));
  const double* __restrict m = mag.data() + o - 1;
  for (int c = 0; c < 6; ++c) {
    const double* __restrict a = u[kPair[c][0]].data() + o - 1;
    const double* __restrict b = u[kPair[c][1]].data() + o - 1;
    const double* __restrict sc = s[c].data() + o - 1;
    double* __restrict uu = raw.data();
    double* __restrict ms = raw.data() + w;
#pragma GCC ivdep
    for (std::size_t i = 0; i < w; ++i) {
      uu[i] = a[i] * b[i];
      ms[i] = m[i] * sc[i];
    }
    filter_x(uu + 1, nx, row(kUu + c));
    filter_x(ms + 1, nx, row(kMagS + c));
  }
}

// Filters along z (rows lo, mid, hi, each filtered along x) and adds the
// row's L:M and M:M to lm, mm; cell holds the 2 nx values per cell.
void add_contractions(const double* __restrict lo, const double* __restrict mid,
                      const double* __restrict hi, int nx, double delta2, double a2,
                      double* __restrict cell, double& lm, double& mm) {
  const auto z = [&](int q, int i) {
    const std::size_t p = static_cast<std::size_t>(q) * nx + i;
    return 0.25 * lo[p] + 0.5 * mid[p] + 0.25 * hi[p];
  };
  // Per cell first, so the loop over i vectorises; then summed in order.
  for (int i = 0; i < nx; ++i) {
    double uf[3], sf[6], sf2 = 0.0;
    for (int c = 0; c < 3; ++c)
      uf[c] = z(c, i);
    for (int c = 0; c < 6; ++c) {
      sf[c] = z(kS + c, i);
      sf2 += kWeight[c] * sf[c] * sf[c];
    }
    const double mag_f = std::sqrt(2.0 * sf2);
    double cl = 0.0, cm = 0.0;
    for (int c = 0; c < 6; ++c) {
      const double l = z(kUu + c, i) - uf[kPair[c][0]] * uf[kPair[c][1]];
      const double m = 2.0 * delta2 * (z(kMagS + c, i) - a2 * mag_f * sf[c]);
      cl += kWeight[c] * l * m;
      cm += kWeight[c] * m * m;
    }
    cell[i] = cl;
    cell[nx + i] = cm;
  }
  double row_lm = 0.0, row_mm = 0.0;
  for (int i = 0; i < nx; ++i) {
    row_lm += cell[i];
    row_mm += cell[nx + i];
  }
  lm += row_lm;
  mm += row_mm;
}

} // namespace

void germano_plane_sums(const ChannelGrid& g, const std::array<Field3, 3>& u,
                        const std::array<Field3, 6>& s, const Field3& mag, double a2,
                        std::vector<double>& sums) {
  const int nx = g.nx, nzl = g.nz_local;
  const std::size_t row = static_cast<std::size_t>(kQuantities) * nx;
  std::vector<double> raw(2 * (static_cast<std::size_t>(nx) + 2));
  std::vector<double> rows(3 * row), cell(2 * static_cast<std::size_t>(nx));
  // Row k's x-filtered quantities in slot (k + 3) % 3: k - 1, k and k + 1 in turn.
  const auto slot = [&](int k) {
    return rows.data() + static_cast<std::size_t>((k + 3) % 3) * row;
  };
  for (int j = 0; j < g.ny; ++j) {
    const double delta2 = std::pow(g.dx * g.dyc(j) * g.dz, 2.0 / 3.0);
    x_filtered_row(u, s, mag, nx, j, -1, raw, slot(-1));
    x_filtered_row(u, s, mag, nx, j, 0, raw, slot(0));
    for (int k = 0; k < nzl; ++k) {
      x_filtered_row(u, s, mag, nx, j, k + 1, raw, slot(k + 1));
      add_contractions(slot(k - 1), slot(k), slot(k + 1), nx, delta2, a2, cell.data(), sums[2 * j],
                       sums[2 * j + 1]);
    }
  }
}

} // namespace salto
