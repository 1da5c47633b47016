#pragma once
// Thin RAII wrappers over MPI: the session (init/finalize) and a communicator
// view with the few collectives the solver uses.
#include <mpi.h>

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
  void barrier() const { MPI_Barrier(comm_); }

private:
  MPI_Comm comm_;
  int rank_ = 0;
  int size_ = 1;
};

} // namespace salto
