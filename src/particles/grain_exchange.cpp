#include "particles/grain_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/halo.hpp"

namespace salto {

GrainExchange::GrainExchange(double lz, std::vector<double> slab_bounds, MPI_Comm comm)
    : lz_(lz), bounds_(std::move(slab_bounds)), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &nranks_);
  if (!bounds_.empty() && bounds_.size() != static_cast<std::size_t>(nranks_) + 1)
    throw std::logic_error("grain slab bounds need nranks + 1 entries");
}

int GrainExchange::owner_of(double z) const {
  const double zw = z - lz_ * std::floor(z / lz_);
  if (bounds_.empty()) return std::min(nranks_ - 1, static_cast<int>(zw / lz_ * nranks_));
  const auto it = std::upper_bound(bounds_.begin(), bounds_.end(), zw);
  return std::clamp(static_cast<int>(it - bounds_.begin()) - 1, 0, nranks_ - 1);
}

std::pair<double, double> GrainExchange::slab_edges() const {
  const double slab = lz_ / nranks_;
  const bool given = !bounds_.empty();
  const double z_lo = given ? bounds_[rank_] : rank_ * slab;
  return {z_lo, given ? bounds_[rank_ + 1] : z_lo + slab};
}

double GrainExchange::outside_slab(double z) const {
  if (nranks_ == 1) return 0.0;
  const auto [z_lo, z_hi] = slab_edges();
  const double zw = z - lz_ * std::floor(z / lz_);
  if (zw >= z_lo && zw < z_hi) return 0.0;
  const double below = zw < z_lo ? z_lo - zw : z_lo + lz_ - zw;
  const double above = zw >= z_hi ? zw - z_hi : zw + lz_ - z_hi;
  return std::min(below, above);
}

bool GrainExchange::near_faces(double z, double band) const {
  const auto [z_lo, z_hi] = slab_edges();
  const double zw = z - lz_ * std::floor(z / lz_);
  return zw - z_lo < band || z_hi - zw < band;
}

std::vector<double> GrainExchange::band_copies(const std::vector<double>& own_records,
                                               std::size_t width, double band) const {
  std::vector<double> copies;
  if (nranks_ == 1) return copies;
  const auto [z_lo, z_hi] = slab_edges();
  std::vector<double> to_down, to_up;
  for (std::size_t q = 0; q + width <= own_records.size(); q += width) {
    const double* rec = own_records.data() + q;
    const double zw = rec[2] - lz_ * std::floor(rec[2] / lz_);
    if (zw - z_lo < band) to_down.insert(to_down.end(), rec, rec + width);
    if (z_hi - zw < band) to_up.insert(to_up.end(), rec, rec + width);
  }
  const NeighbourBuffers in = exchange_with_neighbours(to_down, to_up, comm_);
  std::vector<double> seen_ids; // with two ranks the one neighbour sends both faces
  for (const auto* buf : {&in.from_up, &in.from_down})
    for (std::size_t q = 0; q + width <= buf->size(); q += width) {
      const double* rec = buf->data() + q;
      const double id = rec[width - 1];
      if (std::find(seen_ids.begin(), seen_ids.end(), id) != seen_ids.end()) continue;
      seen_ids.push_back(id);
      copies.insert(copies.end(), rec, rec + width);
    }
  return copies;
}

void GrainExchange::migrate(ParticleStore& store, BassetHistory& basset) const {
  const std::size_t n = store.size();
  std::vector<std::vector<double>> out(nranks_);
  std::vector<char> leaving(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const int owner = owner_of(store.z[p]);
    if (owner == rank_) continue;
    leaving[p] = 1;
    store.pack(p, out[owner]);
    basset.pack(p, out[owner]);
    // The Full method's whole history goes along, its length first.
    const std::vector<double>& full = basset.full_history(p);
    if (basset.method() == BassetMethod::Full) {
      out[owner].push_back(static_cast<double>(full.size()));
      out[owner].insert(out[owner].end(), full.begin(), full.end());
    }
  }
  std::vector<int> send_counts(nranks_), recv_counts(nranks_), sdispl(nranks_), rdispl(nranks_);
  for (int r = 0; r < nranks_; ++r)
    send_counts[r] = static_cast<int>(out[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_);
  std::vector<double> send, recv;
  for (int r = 0, s = 0, q = 0; r < nranks_; ++r) {
    sdispl[r] = s;
    rdispl[r] = q;
    s += send_counts[r];
    q += recv_counts[r];
    send.insert(send.end(), out[r].begin(), out[r].end());
  }
  recv.resize(static_cast<std::size_t>(rdispl[nranks_ - 1] + recv_counts[nranks_ - 1]));
  MPI_Alltoallv(send.data(), send_counts.data(), sdispl.data(), MPI_DOUBLE, recv.data(),
                recv_counts.data(), rdispl.data(), MPI_DOUBLE, comm_);
  // Compact the staying grains, then append the arrivals.
  std::size_t keep = 0;
  for (std::size_t p = 0; p < n; ++p)
    if (!leaving[p]) {
      store.copy(p, keep);
      basset.copy(p, keep);
      ++keep;
    }
  const std::size_t rec = ParticleStore::kRecord + basset.doubles_per_particle();
  store.resize(keep);
  basset.resize(keep);
  for (std::size_t at = 0; at + rec <= recv.size();) {
    const std::size_t p = store.size();
    store.resize(p + 1);
    basset.resize(p + 1);
    store.unpack(p, recv.data() + at);
    basset.unpack(p, recv.data() + at + ParticleStore::kRecord);
    at += rec;
    if (basset.method() == BassetMethod::Full) {
      const auto length = static_cast<std::size_t>(recv[at]);
      basset.set_full_history(
          p, std::vector<double>(recv.begin() + static_cast<std::ptrdiff_t>(at + 1),
                                 recv.begin() + static_cast<std::ptrdiff_t>(at + 1 + length)));
      at += 1 + length;
    }
  }
}

} // namespace salto
