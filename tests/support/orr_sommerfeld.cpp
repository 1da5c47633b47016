#include "orr_sommerfeld.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace salto {

namespace {

using Complex = std::complex<double>;

// Chebyshev points y_j = cos(pi j / n) and the differentiation matrix on them.
Eigen::MatrixXd chebyshev_derivative(int n, std::vector<double>& y) {
  y.resize(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j)
    y[static_cast<std::size_t>(j)] = std::cos(std::numbers::pi * j / n);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n + 1, n + 1);
  auto weight = [&](int j) { return ((j == 0 || j == n) ? 2.0 : 1.0) * (j % 2 ? -1.0 : 1.0); };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j)
      if (i != j)
        d(i, j) = weight(i) / weight(j) /
                  (y[static_cast<std::size_t>(i)] - y[static_cast<std::size_t>(j)]);
    d(i, i) = -d.row(i).sum(); // a constant has zero derivative
  }
  return d;
}

} // namespace

OrrSommerfeldMode::OrrSommerfeldMode(double reynolds, double alpha, int n) : alpha_(alpha) {
  if (n < 8) throw std::invalid_argument("OrrSommerfeldMode: at least 8 Chebyshev intervals");
  const Eigen::MatrixXd d = chebyshev_derivative(n, nodes_);
  const Eigen::MatrixXd d2 = d * d, d3 = d2 * d, d4 = d3 * d;
  const int m = n - 1; // interior nodes, the unknowns v^_1 .. v^_{n-1}
  Eigen::VectorXd y(n + 1), one_minus_y2(n + 1), s(n + 1);
  for (int j = 0; j <= n; ++j) {
    y(j) = nodes_[static_cast<std::size_t>(j)];
    one_minus_y2(j) = 1.0 - y(j) * y(j);
    s(j) = (j == 0 || j == n) ? 0.0 : 1.0 / one_minus_y2(j); // f = S v^
  }
  // D^4 of v^ = (1 - y^2) f: (1 - y^2) f'''' - 8 y f''' - 12 f''.
  const Eigen::MatrixXd fourth =
      (one_minus_y2.asDiagonal() * d4 - 8.0 * y.asDiagonal() * d3 - 12.0 * d2) * s.asDiagonal();
  const Eigen::MatrixXd i_m = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd lap = d2.block(1, 1, m, m) - alpha * alpha * i_m; // D^2 - alpha^2
  const Eigen::MatrixXd lap2 = fourth.block(1, 1, m, m) -
                               2.0 * alpha * alpha * d2.block(1, 1, m, m) +
                               std::pow(alpha, 4) * i_m;
  const Eigen::VectorXd u = one_minus_y2.segment(1, m); // U = 1 - y^2, U'' = -2
  const Complex i_alpha_re(0.0, alpha * reynolds);
  const Eigen::MatrixXcd a =
      (u.asDiagonal() * lap + 2.0 * i_m).cast<Complex>() - lap2.cast<Complex>() / i_alpha_re;
  const Eigen::MatrixXcd b_inv_a = lap.cast<Complex>().partialPivLu().solve(a);
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(b_inv_a);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("OrrSommerfeldMode: the eigensolver did not converge");
  Eigen::Index best = 0;
  for (Eigen::Index k = 1; k < solver.eigenvalues().size(); ++k)
    if (solver.eigenvalues()(k).imag() > solver.eigenvalues()(best).imag()) best = k;
  c_ = solver.eigenvalues()(best);
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(n + 1);
  v.segment(1, m) = solver.eigenvectors().col(best);
  Eigen::Index peak = 0;
  v.cwiseAbs().maxCoeff(&peak);
  v /= v(peak); // max |v^| = 1, real at its maximum (on the nodes)
  const Eigen::VectorXcd f = s.cast<Complex>().asDiagonal() * v;
  const Eigen::VectorXcd df = d.cast<Complex>() * f;
  f_.assign(f.data(), f.data() + f.size());
  df_.assign(df.data(), df.data() + df.size());
}

std::complex<double> OrrSommerfeldMode::interpolate(const std::vector<std::complex<double>>& values,
                                                    double y) const {
  // Barycentric formula on the Chebyshev points (weights (-1)^j, halved at the ends).
  const int n = static_cast<int>(nodes_.size()) - 1;
  Complex num = 0.0;
  double den = 0.0;
  for (int j = 0; j <= n; ++j) {
    const double dy = y - nodes_[static_cast<std::size_t>(j)];
    if (dy == 0.0) return values[static_cast<std::size_t>(j)];
    const double w = ((j == 0 || j == n) ? 0.5 : 1.0) * (j % 2 ? -1.0 : 1.0) / dy;
    num += w * values[static_cast<std::size_t>(j)];
    den += w;
  }
  return num / den;
}

std::complex<double> OrrSommerfeldMode::v(double y) const {
  return (1.0 - y * y) * interpolate(f_, y);
}

std::complex<double> OrrSommerfeldMode::dv_dy(double y) const {
  return -2.0 * y * interpolate(f_, y) + (1.0 - y * y) * interpolate(df_, y);
}

} // namespace salto
