#pragma once
// Thin RAII wrappers over MPI: the session (init/finalize) and a communicator
// view with the few collectives the solver uses.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace salto {

class MpiSession {
public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

private:
  bool owns_ = false;
};

class Comm {
public:
  explicit Comm(MPI_Comm comm = MPI_COMM_WORLD);
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool is_root() const { return rank_ == 0; }
  [[nodiscard]] MPI_Comm get() const { return comm_; }

  [[nodiscard]] double sum(double local) const;
  [[nodiscard]] double max(double local) const;
  [[nodiscard]] long long sum(long long local) const;
  void sum_in_place(std::vector<double>& values) const;
  // Every rank's `mine` concatenated in rank order on the root (empty elsewhere).
  [[nodiscard]] std::vector<double> gather_to_root(const std::vector<double>& mine) const;
  // Records of `width` doubles from every rank, on the root, sorted by their
  // first entry (an id), so the order does not depend on the rank count.
  template <std::size_t width>
  [[nodiscard]] std::vector<std::array<double, width>>
  gather_rows_by_id(const std::vector<double>& mine) const {
    const std::vector<double> all = gather_to_root(mine);
    std::vector<std::array<double, width>> rows(all.size() / width);
    for (std::size_t q = 0; q < rows.size(); ++q)
      std::copy(all.begin() + static_cast<std::ptrdiff_t>(width * q),
                all.begin() + static_cast<std::ptrdiff_t>(width * q + width), rows[q].begin());
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
    return rows;
  }
  void barrier() const { MPI_Barrier(comm_); }

private:
  MPI_Comm comm_;
  int rank_ = 0;
  int size_ = 1;
};

} // namespace salto
