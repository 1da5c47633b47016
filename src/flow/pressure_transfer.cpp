#include "flow/pressure_transfer.hpp"

namespace salto {

namespace {
// The two coarse cells a fine cell f interpolates from, and the weight of the
// second: ratio 2 puts f = 2F + a at 3/4 of F and 1/4 of its neighbour on
// a's side (F - 1 for a = 0, F + 1 for a = 1); ratio 1 is the identity.
struct Pair {
  int near, far;
  double far_weight;
};
Pair pair_of(int f, int ratio) {
  if (ratio == 1) return {f, f, 0.0};
  const int near = f / 2;
  return {near, f % 2 == 0 ? near - 1 : near + 1, 0.25};
}
int wrap(int i, int n) {
  return (i + n) % n;
}
} // namespace

PressureTransfer::PressureTransfer(const ChannelGrid& g, const PressureLevel& fine,
                                   const PressureLevel& coarse, MPI_Comm comm)
    : fine_(fine), coarse_(coarse), ny_(g.ny), rank_(g.rank), nranks_(g.nranks), comm_(comm),
      coarse_below_(static_cast<std::size_t>(coarse.nx) * g.ny),
      coarse_above_(coarse_below_.size()), fine_below_(static_cast<std::size_t>(fine.nx) * g.ny),
      fine_above_(fine_below_.size()) {}

void PressureTransfer::interpolate_add(const double* coarse, double* fine) {
  exchange_neighbour_planes(coarse, coarse_, ny_, rank_, nranks_, comm_, coarse_below_.data(),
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
    // Aligned levels: local fine plane k belongs to local coarse plane k / rz.
    const Pair pz = pair_of(k, coarse_.rz);
    const double* near_plane = plane(pz.near);
    const double* far_plane = plane(pz.far);
    const double wz_near = 1.0 - pz.far_weight, wz_far = pz.far_weight;
    for (int i = 0; i < fine_.nx; ++i) {
      const Pair px = pair_of(i, coarse_.rx);
      const std::size_t near_x = static_cast<std::size_t>(px.near) * ny;
      const std::size_t far_x = static_cast<std::size_t>(wrap(px.far, ncx)) * ny;
      const double wx_near = 1.0 - px.far_weight, wx_far = px.far_weight;
      const double w_nn = wx_near * wz_near, w_fn = wx_far * wz_near;
      const double w_nf = wx_near * wz_far, w_ff = wx_far * wz_far;
      double* out = fine + k * fine_plane + static_cast<std::size_t>(i) * ny;
      for (int j = 0; j < ny; ++j)
        out[j] += w_nn * near_plane[near_x + j] + w_fn * near_plane[far_x + j] +
                  w_nf * far_plane[near_x + j] + w_ff * far_plane[far_x + j];
    }
  }
}

void PressureTransfer::restrict_to(const double* fine, double* coarse) {
  exchange_neighbour_planes(fine, fine_, ny_, rank_, nranks_, comm_, fine_below_.data(),
                            fine_above_.data());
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
