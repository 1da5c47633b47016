#include "coupling/flow_levels.hpp"

#include <algorithm>

#include "core/halo.hpp"

namespace salto {

namespace {
// The ghost planes of records from the neighbour ranks (periodic in z).
template <int N> void exchange_record_planes(NodeRecords<N>& r, MPI_Comm comm) {
  exchange_ghost_planes(r.plane(0), r.stride_z(), r.nz_local(), r.ghosts_z(), comm);
}
} // namespace

FlowLevels::FlowLevels(const ChannelGrid& g, const SampleNeeds& needs, bool single_copy)
    : g_(g), needs_(needs), velocity_(g.nx, g.ny, g.nz_local, kVelocityGhosts) {
  if (needs.vorticity || needs.dudt)
    derived_ = NodeRecords<kDerivedValues>(g.nx, g.ny, g.nz_local, 1);
  if (!single_copy) return;
  velocity_single_ = NodeRecords<kVelocityValues, float>(g.nx, g.ny, g.nz_local, kVelocityGhosts);
  if (!derived_.empty())
    derived_single_ = NodeRecords<kDerivedValues, float>(g.nx, g.ny, g.nz_local, 1);
}

namespace {
template <int N>
void copy_rows_to_single(const NodeRecords<N>& from, NodeRecords<N, float>& to, int slot,
                         int rows) {
  if (to.empty()) return;
  const int last = std::min(rows, from.ny());
  for (int k = -from.ghosts_z(); k < from.nz_local() + from.ghosts_z(); ++k)
    for (int j = -1; j <= last; ++j) {
      const double* in = from.at(-1, j, k);
      float* out = to.at(-1, j, k);
      for (std::ptrdiff_t q = slot; q < N * (from.nx() + 2); q += 2)
        out[q] = static_cast<float>(in[q]);
    }
}
} // namespace

void FlowLevels::copy_single(int slot, int rows) {
  copy_rows_to_single(velocity_, velocity_single_, slot, rows);
  copy_rows_to_single(derived_, derived_single_, slot, rows);
}

void FlowLevels::write_velocity(const Field3& u, const Field3& v, const Field3& w, int slot,
                                int rows, MPI_Comm comm) {
  const Field3* parts[3] = {&u, &v, &w};
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = -1; j <= rows; ++j) {
      double* to = velocity_.at(-1, j, k) + slot;
      const double* from[3];
      for (int q = 0; q < 3; ++q)
        from[q] = parts[q]->data() + parts[q]->index(-1, j, k);
      for (int i = 0; i < g_.nx + 2; ++i, to += kVelocityValues) {
        to[0] = from[0][i];
        to[2] = from[1][i];
        to[4] = from[2][i];
      }
    }
  exchange_record_planes(velocity_, comm);
}

void FlowLevels::compute_derived(int slot, int rows, MPI_Comm comm) {
  if (derived_.empty()) return;
  const int nx = g_.nx, ny = g_.ny, nzl = g_.nz_local;
  const bool all_rows = rows >= ny;
  // Row j reads the centred velocity of j + 1, which reads v on face j + 2.
  const int last = all_rows ? ny - 1 : rows - 2;
  auto vel = [&](int i, int j, int k, int q) { return velocity_.at(i, j, k)[2 * q + slot]; };
  // Velocity at cell centres: x periodic (wrapped: the centre of ghost cell
  // nx needs a face the records do not hold), z from the ghost planes, y with
  // the wall ghosts (v is odd about each wall: its ghost centre mirrors the first).
  auto centred = [&](int i, int j, int k, double c[3]) {
    i = (i + nx) % nx;
    c[0] = 0.5 * (vel(i, j, k, 0) + vel(i + 1, j, k, 0));
    c[2] = 0.5 * (vel(i, j, k, 2) + vel(i, j, k + 1, 2));
    if (j < 0)
      c[1] = -0.5 * (vel(i, 0, k, 1) + vel(i, 1, k, 1));
    else if (j >= ny)
      c[1] = -0.5 * (vel(i, ny - 1, k, 1) + vel(i, ny, k, 1));
    else
      c[1] = 0.5 * (vel(i, j, k, 1) + vel(i, j + 1, k, 1));
  };
  for (int k = 0; k < nzl; ++k)
    for (int j = 0; j <= last; ++j)
      for (int i = 0; i < nx; ++i) {
        double c[3], xm[3], xp[3], ym[3], yp[3], zm[3], zp[3];
        centred(i, j, k, c);
        centred(i - 1, j, k, xm);
        centred(i + 1, j, k, xp);
        centred(i, j - 1, k, ym);
        centred(i, j + 1, k, yp);
        centred(i, j, k - 1, zm);
        centred(i, j, k + 1, zp);
        double ddx[3], ddy[3], ddz[3];
        for (int q = 0; q < 3; ++q) {
          ddx[q] = (xp[q] - xm[q]) / (2.0 * g_.dx);
          ddy[q] = (yp[q] - ym[q]) / (g_.yc(j + 1) - g_.yc(j - 1));
          ddz[q] = (zp[q] - zm[q]) / (2.0 * g_.dz);
        }
        double* d = derived_.at(i, j, k) + slot;
        if (needs_.vorticity) {
          d[0] = ddy[2] - ddz[1];
          d[2] = ddz[0] - ddx[2];
          d[4] = ddx[1] - ddy[0];
        }
        if (needs_.dudt)
          for (int q = 0; q < 3; ++q)
            d[6 + 2 * q] = c[0] * ddx[q] + c[1] * ddy[q] + c[2] * ddz[q];
      }
  fill_derived_ghosts(slot, last, all_rows);
  exchange_record_planes(derived_, comm);
}

void FlowLevels::fill_derived_ghosts(int slot, int last, bool all_rows) {
  const int nx = g_.nx, ny = g_.ny;
  // Linear extrapolation to the wall ghosts in y; periodic in x (z: the planes' exchange).
  for (int k = 0; k < g_.nz_local; ++k) {
    for (int i = 0; i < nx; ++i)
      for (int q = slot; q < kDerivedValues; q += 2) {
        derived_.at(i, -1, k)[q] = 2.0 * derived_.at(i, 0, k)[q] - derived_.at(i, 1, k)[q];
        if (all_rows)
          derived_.at(i, ny, k)[q] =
              2.0 * derived_.at(i, ny - 1, k)[q] - derived_.at(i, ny - 2, k)[q];
      }
    for (int j = -1; j <= (all_rows ? ny : last); ++j)
      for (int q = slot; q < kDerivedValues; q += 2) {
        derived_.at(-1, j, k)[q] = derived_.at(nx - 1, j, k)[q];
        derived_.at(nx, j, k)[q] = derived_.at(0, j, k)[q];
      }
  }
}

void FlowLevels::push_fields(const Field3& u, const Field3& v, const Field3& w, double time,
                             MPI_Comm comm, double top) {
  const int slot = 1 - later_;
  // The face row below `top`, then the rows its stencils read: velocity rows
  // -1..rows, derived rows 0..rows-2 (a derived value on row j reads v on
  // face j + 2), so stencils on rows up to rows - 3 are whole.
  const auto above =
      std::upper_bound(g_.y_face.begin(), g_.y_face.end(), std::clamp(top, 0.0, 2.0));
  const int face_row = static_cast<int>(above - g_.y_face.begin()) - 1;
  const int rows = std::min(std::max(face_row + 4, 4), g_.ny);
  write_velocity(u, v, w, slot, rows, comm);
  compute_derived(slot, rows, comm);
  copy_single(slot, rows);
  top_row_[slot] = rows >= g_.ny ? g_.ny : rows - 3;
  time_[slot] = time;
  later_ = slot;
  single_ = empty_;
  empty_ = false;
}

void FlowLevels::set(const FlowSnapshot& earlier, const FlowSnapshot& later, MPI_Comm comm) {
  if (empty_ || later_time() != earlier.time) hold(earlier, comm);
  push(later, comm);
}

} // namespace salto
