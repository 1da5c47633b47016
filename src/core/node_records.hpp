#pragma once
// N values per node of the local z-slab, stored together (array of records),
// on the index space of Field3: i in [-1, nx], j in [-1, ny], k in
// [-ghosts_z, nz_local + ghosts_z). Where one point reads several fields at
// the same nodes (a grain reads u, v, w, or its six derived fields), the
// values share cache lines instead of sitting in N separate arrays.
#include <cstddef>
#include <type_traits>
#include <vector>

#include "core/field.hpp"

namespace salto {

// T: double, or float for a single-precision copy the grains may read.
template <int N, class T = double> class NodeRecords {
public:
  NodeRecords() = default;
  NodeRecords(int nx, int ny, int nz_local, int ghosts_z)
      : nx_(nx), ny_(ny), nzl_(nz_local), gz_(ghosts_z), sy_(N * (nx + 2)),
        sz_(static_cast<std::ptrdiff_t>(N) * (nx + 2) * (ny + 2)),
        data_(static_cast<std::size_t>(sz_) * (nz_local + 2 * ghosts_z), T(0)) {}

  // Offset of node (i, j, k)'s first value.
  [[nodiscard]] std::ptrdiff_t offset(int i, int j, int k) const {
    return N * (i + 1) + sy_ * (j + 1) + sz_ * (k + gz_);
  }
  T* at(int i, int j, int k) { return data_.data() + offset(i, j, k); }
  [[nodiscard]] const T* at(int i, int j, int k) const { return data_.data() + offset(i, j, k); }
  // Value c of every node as a strided scalar field.
  [[nodiscard]] FieldView view(int c) const requires std::is_same_v<T, double> {
    return {data_.data() + offset(0, 0, 0) + c, N, sy_, sz_, gz_};
  }
  // The whole x-y plane k (ghost rows and columns included), stride_z() values.
  T* plane(int k) { return at(-1, -1, k); }
  [[nodiscard]] std::ptrdiff_t stride_y() const { return sy_; }
  [[nodiscard]] std::ptrdiff_t stride_z() const { return sz_; }
  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] int nz_local() const { return nzl_; }
  [[nodiscard]] int ghosts_z() const { return gz_; }
  [[nodiscard]] bool empty() const { return data_.empty(); }
  [[nodiscard]] std::size_t size() const { return data_.size(); }

private:
  int nx_ = 0, ny_ = 0, nzl_ = 0, gz_ = 1;
  std::ptrdiff_t sy_ = 0, sz_ = 0;
  std::vector<T> data_;
};

} // namespace salto
