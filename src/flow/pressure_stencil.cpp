#include "flow/pressure_stencil.hpp"

#include <algorithm>

#include "flow/wall_normal_stencil.hpp"

namespace salto {

PressureStencil::PressureStencil(const ChannelGrid& g, const PressureLevel& level, MPI_Comm comm)
    : level_(level), ny_(g.ny), comm_(comm), couple_x_(g.ny), couple_z_(g.ny), couple_south_(g.ny),
      couple_north_(g.ny), diagonal_(g.ny), lower_(g.ny), inv_pivot_(g.ny), upper_prime_(g.ny),
      below_(static_cast<std::size_t>(level.nx) * g.ny),
      above_(static_cast<std::size_t>(level.nx) * g.ny) {
  const double dx2 = 1.0 / (level.dx * level.dx), dz2 = 1.0 / (level.dz * level.dz);
  double previous_upper = 0.0;
  for (int j = 0; j < g.ny; ++j) {
    const double vol = level.dx * g.dyc(j) * level.dz;
    const double south = j > 0 ? wall_normal::centre_south(g, j, vol) : 0.0;
    const double north = j < g.ny - 1 ? wall_normal::centre_north(g, j, vol) : 0.0;
    couple_x_[j] = vol * dx2;
    couple_z_[j] = vol * dz2;
    // Row j of the line operator: -south, diag, -north (as in the assembled matrix).
    const double diag = 2.0 * vol * dx2 + 2.0 * vol * dz2 + south + north;
    couple_south_[j] = south;
    couple_north_[j] = north;
    diagonal_[j] = diag;
    lower_[j] = -south;
    inv_pivot_[j] = 1.0 / (diag - lower_[j] * previous_upper);
    upper_prime_[j] = -north * inv_pivot_[j];
    previous_upper = upper_prime_[j];
  }
}

void PressureStencil::exchange_planes(const double* z) {
  exchange_neighbour_planes(z, level_, ny_, comm_, below_.data(), above_.data());
}

template <bool with_neighbours>
void PressureStencil::solve_lines(const double* r, double* z, int colour) {
  const int nx = level_.nx, ny = ny_;
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  for (int k = 0; k < level_.nz_local; ++k) {
    const double* z_below = k > 0 ? z + (k - 1) * plane : below_.data();
    const double* z_above = k < level_.nz_local - 1 ? z + (k + 1) * plane : above_.data();
    const int first_i = (colour + level_.k0 + k) % 2; // i + k has the colour's parity
    for (int i = first_i; i < nx; i += 2) {
      const std::size_t line = k * plane + static_cast<std::size_t>(i) * ny;
      const std::size_t west = static_cast<std::size_t>((i + nx - 1) % nx) * ny;
      const std::size_t east = static_cast<std::size_t>((i + 1) % nx) * ny;
      const double* zp = z + k * plane;
      double* out = z + line;
      const double* rhs = r + line;
      // Forward elimination with the other colour's neighbours moved to the
      // right-hand side, then back substitution.
      double carried = 0.0;
      for (int j = 0; j < ny; ++j) {
        double d = rhs[j];
        if constexpr (with_neighbours)
          d += couple_x_[j] * (zp[west + j] + zp[east + j]) +
               couple_z_[j] * (z_below[i * ny + j] + z_above[i * ny + j]);
        carried = (d - lower_[j] * carried) * inv_pivot_[j];
        out[j] = carried;
      }
      for (int j = ny - 2; j >= 0; --j)
        out[j] -= upper_prime_[j] * out[j + 1];
    }
  }
}

void PressureStencil::multiply(const double* x, double* y) {
  const int nx = level_.nx, ny = ny_;
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  exchange_planes(x);
  for (int k = 0; k < level_.nz_local; ++k) {
    const double* x_below = k > 0 ? x + (k - 1) * plane : below_.data();
    const double* x_above = k < level_.nz_local - 1 ? x + (k + 1) * plane : above_.data();
    const double* xp = x + k * plane;
    for (int i = 0; i < nx; ++i) {
      const std::size_t line = static_cast<std::size_t>(i) * ny;
      const std::size_t west = static_cast<std::size_t>((i + nx - 1) % nx) * ny;
      const std::size_t east = static_cast<std::size_t>((i + 1) % nx) * ny;
      const double* c = xp + line;
      double* out = y + k * plane + line;
      for (int j = 0; j < ny; ++j) {
        double v = diagonal_[j] * c[j] - couple_x_[j] * (xp[west + j] + xp[east + j]) -
                   couple_z_[j] * (x_below[line + j] + x_above[line + j]);
        if (j > 0) v -= couple_south_[j] * c[j - 1];
        if (j < ny - 1) v -= couple_north_[j] * c[j + 1];
        out[j] = v;
      }
    }
  }
}

void PressureStencil::zebra_sweep_from(const double* b, double* x, bool red_first) {
  // Line Gauss-Seidel: each line solved with its neighbours' current values,
  // the other colour's old ones first, then the new ones.
  const int first = red_first ? 0 : 1;
  exchange_planes(x);
  solve_lines<true>(b, x, first);
  exchange_planes(x);
  solve_lines<true>(b, x, 1 - first);
}

void PressureStencil::zebra_sweep(const double* r, double* z, bool red_first) {
  // No clearing of z: the first colour's lines are written without reading
  // neighbours, the second's read only the first's.
  const int first = red_first ? 0 : 1;
  solve_lines<false>(r, z, first); // the correction starts at zero: no neighbours
  exchange_planes(z);
  solve_lines<true>(r, z, 1 - first);
}

} // namespace salto
