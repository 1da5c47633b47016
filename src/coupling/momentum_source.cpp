#include "coupling/momentum_source.hpp"

#include <algorithm>
#include <cmath>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

MomentumSource::MomentumSource(const ChannelGrid& g, double d_over_h, MPI_Comm comm,
                               double crest_height)
    : g_(g), interp_(g), scale_(d_over_h), grain_volume_(M_PI / 6.0 * std::pow(d_over_h, 3)),
      crest_(crest_height), comm_(comm), mx_(g.nx, g.ny, g.nz_local, kGhosts),
      my_(g.nx, g.ny, g.nz_local, kGhosts), mz_(g.nx, g.ny, g.nz_local, kGhosts) {
  for (int j = -1; j <= g.ny; ++j)
    y_centres_.push_back(g.yc(j));
  y_faces_ = g.y_face;
}

std::vector<std::pair<int, double>> averaged_linear_weights(const std::vector<double>& nodes,
                                                            double lo, double hi) {
  const int n = static_cast<int>(nodes.size());
  // The node below y (clamped at the ends) and y's place between it and the next.
  auto below = [&](double y) {
    const auto a =
        static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), y) - nodes.begin());
    return std::clamp(a - 1, 0, n - 2);
  };
  auto place = [&](int a, double y) {
    return std::clamp((y - nodes[a]) / (nodes[a + 1] - nodes[a]), 0.0, 1.0);
  };
  // The nodes that can take a share: first .. first + w.size() - 1.
  const int first = below(lo), last = below(hi) + 1;
  std::vector<std::pair<int, double>> w;
  for (int j = first; j <= last; ++j)
    w.emplace_back(j, 0.0);
  if (!(hi > lo)) {
    w[0].second += 1.0 - place(first, lo);
    w[1].second += place(first, lo);
    return w;
  }
  // The weights are linear between nodes: the trapezoid rule over the pieces
  // of [lo, hi] that the nodes cut is exact.
  double from = lo;
  for (int j = first; j <= last + 1; ++j) {
    const double to = j <= last && j < n && nodes[j] < hi ? nodes[j] : hi;
    if (to <= from) continue;
    const double share = 0.5 * (to - from) / (hi - lo);
    const int a = below(0.5 * (from + to)); // the piece lies between a and a + 1
    const double f_lo = place(a, from), f_hi = place(a, to);
    w[a - first].second += share * ((1.0 - f_lo) + (1.0 - f_hi));
    w[a + 1 - first].second += share * (f_lo + f_hi);
    from = to;
    if (to >= hi) break;
  }
  std::erase_if(w, [](const auto& q) { return q.second == 0.0; });
  return w;
}

void MomentumSource::deposit(const Vec3& x, const Vec3& impulse) {
  const Vec3 r(x.x() * scale_, crest_ + x.y() * scale_, x.z() * scale_);
  // Momentum the fluid receives: minus the grain's, rho = 1, velocity u* = u_tau.
  const Vec3 m = -grain_volume_ * impulse;
  const std::pair<Field3*, Staggering> parts[3] = {
      {&mx_, Staggering::UFace}, {&my_, Staggering::VFace}, {&mz_, Staggering::WFace}};
  for (int c = 0; c < 3; ++c) {
    if (m[c] == 0.0) continue;
    Field3& f = *parts[c].first;
    const auto s = interp_.locate(parts[c].second, r, kGhosts);
    // y: over the grain's height; the nodes' first index is -1 for centres, 0 for faces.
    const bool face = parts[c].second == Staggering::VFace;
    const auto rows = averaged_linear_weights(face ? y_faces_ : y_centres_, r.y() - 0.5 * scale_,
                                              r.y() + 0.5 * scale_);
    for (const auto& [row, wy] : rows) {
      const int j = row - (face ? 0 : 1);
      for (int dk = 0; dk < 2; ++dk)
        for (int di = 0; di < 2; ++di) {
          const double w = (di ? s.fx : 1 - s.fx) * wy * (dk ? s.fz : 1 - s.fz);
          f(s.i + di, j, s.k + dk) += w * m[c];
        }
    }
  }
}

void MomentumSource::fold_ghosts(Field3& f, bool face_in_y) {
  // z and x: what fell on the ghosts belongs to the neighbours' (or the
  // periodic images') nodes.
  exchange_halo(f, comm_, HaloMode::Add);
  // y: what fell on the wall ghosts (or on the fixed wall faces of v) goes to
  // the first interior node, so nothing is lost.
  const int nx = g_.nx, ny = g_.ny;
  for (int k = 0; k < g_.nz_local; ++k)
    for (int i = 0; i < nx; ++i) {
      if (face_in_y) {
        f(i, 1, k) += f(i, 0, k) + f(i, -1, k);
        f(i, ny - 1, k) += f(i, ny, k);
        f(i, 0, k) = f(i, -1, k) = f(i, ny, k) = 0.0;
      } else {
        f(i, 0, k) += f(i, -1, k);
        f(i, ny - 1, k) += f(i, ny, k);
        f(i, -1, k) = f(i, ny, k) = 0.0;
      }
    }
}

Vec3 MomentumSource::apply(ChannelFlow& flow) {
  fold_ghosts(mx_, false);
  fold_ghosts(my_, true);
  fold_ghosts(mz_, false);
  FlowState& s = flow.state();
  Vec3 added = Vec3::Zero();
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < g_.ny; ++j)
      for (int i = 0; i < g_.nx; ++i) {
        const double vc = g_.dx * g_.dyc(j) * g_.dz;
        s.u(i, j, k) += mx_(i, j, k) / vc;
        s.w(i, j, k) += mz_(i, j, k) / vc;
        added.x() += mx_(i, j, k);
        added.z() += mz_(i, j, k);
        if (j > 0) {
          s.v(i, j, k) += my_(i, j, k) / (g_.dx * g_.dyf(j) * g_.dz);
          added.y() += my_(i, j, k);
        }
      }
  mx_.fill(0.0);
  my_.fill(0.0);
  mz_.fill(0.0);
  flow.project(); // the increments are not divergence-free
  const Comm c(comm_);
  return {c.sum(added.x()), c.sum(added.y()), c.sum(added.z())};
}

Vec3 fluid_momentum(const ChannelFlow& flow) {
  const ChannelGrid& g = flow.grid();
  const FlowState& s = flow.state();
  Vec3 m = Vec3::Zero();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double vc = g.dx * g.dyc(j) * g.dz;
        m.x() += s.u(i, j, k) * vc;
        m.z() += s.w(i, j, k) * vc;
        if (j > 0) m.y() += s.v(i, j, k) * g.dx * g.dyf(j) * g.dz;
      }
  const Comm c(flow.comm());
  return {c.sum(m.x()), c.sum(m.y()), c.sum(m.z())};
}

} // namespace salto
