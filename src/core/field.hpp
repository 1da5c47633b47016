#pragma once
// A scalar field on the local z-slab of the channel grid, with one ghost layer
// in x and y and `ghosts_z` ghost planes (1 unless asked) in z: i in [-1, nx],
// j in [-1, ny], k in [-ghosts_z, nz_local + ghosts_z). The x ghosts hold
// periodic copies, the z ghosts the neighbour ranks' planes, the y ghosts the
// wall boundary values. x varies fastest so x lines are contiguous.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace salto {

// A read-only scalar field on the Field3 index space with any strides (a Field3,
// or one value of a NodeRecords); `origin` is node (0, 0, 0).
struct FieldView {
  const double* origin;
  std::ptrdiff_t sx, sy, sz;
  int ghosts_z;
  double operator()(int i, int j, int k) const { return origin[i * sx + j * sy + k * sz]; }
};

class Field3 {
public:
  Field3() = default;
  Field3(int nx, int ny, int nz_local, int ghosts_z = 1)
      : nx_(nx), ny_(ny), nzl_(nz_local), gz_(ghosts_z), sx_(nx + 2), sy_((nx + 2) * (ny + 2)),
        data_(static_cast<std::size_t>(nx + 2) * (ny + 2) * (nz_local + 2 * ghosts_z), 0.0) {}

  [[nodiscard]] std::ptrdiff_t index(int i, int j, int k) const {
    return (i + 1) + static_cast<std::ptrdiff_t>(sx_) * (j + 1) +
           static_cast<std::ptrdiff_t>(sy_) * (k + gz_);
  }
  double& operator()(int i, int j, int k) { return data_[index(i, j, k)]; }
  double operator()(int i, int j, int k) const { return data_[index(i, j, k)]; }

  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] int nz_local() const { return nzl_; }
  [[nodiscard]] int ghosts_z() const { return gz_; }
  // Strides in memory between neighbours in x, y and z.
  [[nodiscard]] std::ptrdiff_t stride_y() const { return sx_; }
  [[nodiscard]] std::ptrdiff_t stride_z() const { return sy_; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  // The whole x-y plane k (ghost rows and columns included).
  double* plane(int k) { return data_.data() + index(-1, -1, k); }
  [[nodiscard]] const double* plane(int k) const { return data_.data() + index(-1, -1, k); }
  [[nodiscard]] std::size_t size() const { return data_.size(); }
  [[nodiscard]] FieldView view() const { return {data_.data() + index(0, 0, 0), 1, sx_, sy_, gz_}; }
  void fill(double value) { std::fill(data_.begin(), data_.end(), value); }

private:
  int nx_ = 0, ny_ = 0, nzl_ = 0, gz_ = 1;
  int sx_ = 0, sy_ = 0;
  std::vector<double> data_;
};

// How many of the n values at v are NaN or infinite (a state that is not
// finite is neither written as a checkpoint nor read back).
inline long long count_nonfinite(const double* v, std::size_t n) {
  return std::count_if(v, v + n, [](double x) { return !std::isfinite(x); });
}

} // namespace salto
