#include "flow/pressure_transfer.hpp"

namespace salto {

namespace {
int wrap(int i, int n) {
  return (i + n) % n;
}
} // namespace

PressureTransfer::PressureTransfer(const ChannelGrid& g, const PressureLevel& fine,
                                   const PressureLevel& coarse, MPI_Comm comm)
    : fine_(fine), coarse_(coarse), ny_(g.ny), comm_(comm),
      coarse_below_(static_cast<std::size_t>(coarse.nx) * g.ny),
      coarse_above_(coarse_below_.size()), fine_below_(static_cast<std::size_t>(fine.nx) * g.ny),
      fine_above_(fine_below_.size()) {}

void PressureTransfer::interpolate_add(const double* coarse, double* fine) {
  exchange_neighbour_planes(coarse, coarse_, ny_, comm_, coarse_below_.data(),
                            coarse_above_.data());
  const int ny = ny_, ncx = coarse_.nx;
  const std::size_t coarse_plane = static_cast<std::size_t>(ncx) * ny;
  const std::size_t fine_plane = static_cast<std::size_t>(fine_.nx) * ny;
  // Local coarse plane K (-1 and nz_local are the neighbours' planes).
  auto plane = [&](int k_local) -> const double* {
    if (k_local < 0) return coarse_below_.data();
    if (k_local >= coarse_.nz_local) return coarse_above_.data();
    return coarse + k_local * coarse_plane;
  };
  for (int k = 0; k < fine_.nz_local; ++k) {
    // Aligned levels: local fine plane k interpolates from local coarse
    // planes lo and lo + 1 (-1 and nz_local being the neighbours' planes).
    const LinearWeights wz = linear_weights(k, coarse_.rz);
    const double* lo_plane = plane(wz.lo);
    const double* hi_plane = plane(wz.lo + 1);
    for (int i = 0; i < fine_.nx; ++i) {
      const LinearWeights wx = linear_weights(i, coarse_.rx);
      const std::size_t lo_x = static_cast<std::size_t>(wrap(wx.lo, ncx)) * ny;
      const std::size_t hi_x = static_cast<std::size_t>(wrap(wx.lo + 1, ncx)) * ny;
      const double w_ll = (1.0 - wx.w_hi) * (1.0 - wz.w_hi), w_hl = wx.w_hi * (1.0 - wz.w_hi);
      const double w_lh = (1.0 - wx.w_hi) * wz.w_hi, w_hh = wx.w_hi * wz.w_hi;
      double* out = fine + k * fine_plane + static_cast<std::size_t>(i) * ny;
      for (int j = 0; j < ny; ++j)
        out[j] += w_ll * lo_plane[lo_x + j] + w_hl * lo_plane[hi_x + j] +
                  w_lh * hi_plane[lo_x + j] + w_hh * hi_plane[hi_x + j];
    }
  }
}

void PressureTransfer::restrict_to(const double* fine, double* coarse) {
  exchange_neighbour_planes(fine, fine_, ny_, comm_, fine_below_.data(), fine_above_.data());
  const int ny = ny_, nfx = fine_.nx;
  const std::size_t coarse_plane = static_cast<std::size_t>(coarse_.nx) * ny;
  const std::size_t fine_plane = static_cast<std::size_t>(nfx) * ny;
  auto plane = [&](int k_local) -> const double* {
    if (k_local < 0) return fine_below_.data();
    if (k_local >= fine_.nz_local) return fine_above_.data();
    return fine + k_local * fine_plane;
  };
  // The transpose of interpolate_add: coarse cell F gathers fine 2F and 2F + 1
  // at 3/4 and fine 2F - 1 and 2F + 2 at 1/4 (ratio 2), or fine F (ratio 1).
  struct Tap {
    int f;
    double w;
  };
  auto taps = [](int c, int ratio, Tap* t) {
    if (ratio == 1) {
      t[0] = {c, 1.0};
      return 1;
    }
    t[0] = {2 * c, 0.75};
    t[1] = {2 * c + 1, 0.75};
    t[2] = {2 * c - 1, 0.25};
    t[3] = {2 * c + 2, 0.25};
    return 4;
  };
  Tap tz[4], tx[4];
  for (int k = 0; k < coarse_.nz_local; ++k) {
    const int nz_taps = taps(k, coarse_.rz, tz);
    for (int i = 0; i < coarse_.nx; ++i) {
      const int nx_taps = taps(i, coarse_.rx, tx);
      double* out = coarse + k * coarse_plane + static_cast<std::size_t>(i) * ny;
      for (int j = 0; j < ny; ++j)
        out[j] = 0.0;
      for (int a = 0; a < nz_taps; ++a) {
        const double* p = plane(tz[a].f);
        for (int b = 0; b < nx_taps; ++b) {
          const double w = tz[a].w * tx[b].w;
          const double* line = p + static_cast<std::size_t>(wrap(tx[b].f, nfx)) * ny;
          for (int j = 0; j < ny; ++j)
            out[j] += w * line[j];
        }
      }
    }
  }
}

} // namespace salto
