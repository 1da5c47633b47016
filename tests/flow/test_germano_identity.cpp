// The dynamic model's plane sums of L:M and M:M by the separable test filter
// against the direct 3 x 3 stencil of the same weights, on fields of random
// values (halos exchanged as the model's are), on this run's ranks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"
#include "flow/germano_identity.hpp"

using namespace salto;

namespace {

// L:M and M:M at cell (i, j, k) straight from the definitions
// (flow/germano_identity.hpp): every filtered quantity a 3 x 3 weighted sum.
std::pair<double, double> direct_contractions(const std::array<Field3, 3>& u,
                                              const std::array<Field3, 6>& s, const Field3& mag,
                                              int i, int j, int k, double delta2, double a2) {
  constexpr double w[3] = {0.25, 0.5, 0.25};
  constexpr int pair[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  constexpr double weight[6] = {1, 1, 1, 2, 2, 2};
  double uf[3] = {}, uuf[6] = {}, sf[6] = {}, ssf[6] = {};
  for (int b = -1; b <= 1; ++b)
    for (int a = -1; a <= 1; ++a) {
      const double q = w[a + 1] * w[b + 1];
      for (int c = 0; c < 3; ++c)
        uf[c] += q * u[c](i + a, j, k + b);
      for (int c = 0; c < 6; ++c) {
        const double sc = s[c](i + a, j, k + b);
        uuf[c] += q * u[pair[c][0]](i + a, j, k + b) * u[pair[c][1]](i + a, j, k + b);
        sf[c] += q * sc;
        ssf[c] += q * mag(i + a, j, k + b) * sc;
      }
    }
  double sf2 = 0.0;
  for (int c = 0; c < 6; ++c)
    sf2 += weight[c] * sf[c] * sf[c];
  const double mag_f = std::sqrt(2.0 * sf2);
  double lm = 0.0, mm = 0.0;
  for (int c = 0; c < 6; ++c) {
    const double l = uuf[c] - uf[pair[c][0]] * uf[pair[c][1]];
    const double m = 2.0 * delta2 * (ssf[c] - a2 * mag_f * sf[c]);
    lm += weight[c] * l * m;
    mm += weight[c] * m * m;
  }
  return {lm, mm};
}

} // namespace

TEST(GermanoIdentity, SeparableFilterGivesTheDirectStencilsPlaneSums) {
  const Comm c;
  GridSpec spec;
  spec.nx = 12, spec.ny = 6, spec.nz = 10, spec.stretching = 1.5;
  const ChannelGrid g(spec, c.rank(), c.size());
  std::array<Field3, 3> u;
  std::array<Field3, 6> s;
  Field3 mag(g.nx, g.ny, g.nz_local);
  std::mt19937_64 rng(17 + c.rank());
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const auto fill = [&](Field3& f) {
    f = Field3(g.nx, g.ny, g.nz_local);
    for (int k = 0; k < g.nz_local; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          f(i, j, k) = value(rng);
    exchange_halo(f, MPI_COMM_WORLD);
  };
  for (Field3& f : u)
    fill(f);
  for (Field3& f : s)
    fill(f);
  fill(mag);
  const double a2 = std::cbrt(36.0);
  std::vector<double> fast(2 * static_cast<std::size_t>(g.ny), 0.0), direct(fast.size(), 0.0);
  germano_plane_sums(g, u, s, mag, a2, fast);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const double delta2 = std::pow(g.dx * g.dyc(j) * g.dz, 2.0 / 3.0);
      for (int i = 0; i < g.nx; ++i) {
        const auto [lm, mm] = direct_contractions(u, s, mag, i, j, k, delta2, a2);
        direct[2 * j] += lm;
        direct[2 * j + 1] += mm;
      }
    }
  c.sum_in_place(fast);
  c.sum_in_place(direct);
  double worst = 0.0;
  for (std::size_t q = 0; q < fast.size(); ++q)
    worst = std::max(worst, std::abs(fast[q] - direct[q]) / std::abs(direct[q]));
  if (c.is_root())
    std::printf("[ germano ] separable against direct plane sums: largest relative difference "
                "%.1e over %d rows\n",
                worst, g.ny);
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(std::abs(direct[0]), 0.0);
}
