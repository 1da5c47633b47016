#include "flow/xz_scheme.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace salto {

namespace {

double fd2_transfer(double theta) {
  return std::cos(0.5 * theta);
}
double fd2_wavenumber(double theta) {
  return 2.0 * std::sin(0.5 * theta);
}
double spectral_transfer(double) {
  return 1.0;
}
double spectral_wavenumber(double theta) {
  return theta;
}

// Lele (1992), appendix C: midpoint interpolation, alpha = 3/10.
double compact6_transfer(double theta) {
  return (1.5 * std::cos(0.5 * theta) + 0.1 * std::cos(1.5 * theta)) /
         (1.0 + 0.6 * std::cos(theta));
}

// Lele (1992), appendix B: midpoint derivative, alpha = 9/62.
double compact6_wavenumber(double theta) {
  const double a = 63.0 / 62.0, b = 17.0 / 62.0, alpha = 9.0 / 62.0;
  return (2.0 * a * std::sin(0.5 * theta) + (2.0 * b / 3.0) * std::sin(1.5 * theta)) /
         (1.0 + 2.0 * alpha * std::cos(theta));
}

} // namespace

const std::vector<XzSchemeTraits>& xz_scheme_table() {
  static const std::vector<XzSchemeTraits> table = {
      {XzScheme::Fd2, "fd2", fd2_transfer, fd2_wavenumber, false},
      {XzScheme::Spectral, "spectral", spectral_transfer, spectral_wavenumber, true},
      {XzScheme::Compact6, "compact6", compact6_transfer, compact6_wavenumber, false}};
  return table;
}

const XzSchemeTraits& xz_scheme_traits(XzScheme scheme) {
  for (const auto& t : xz_scheme_table())
    if (t.scheme == scheme) return t;
  return xz_scheme_table().front();
}

XzScheme xz_scheme_from_text(const std::string& text) {
  std::string names;
  for (const auto& t : xz_scheme_table()) {
    if (text == t.name) return t.scheme;
    names += (names.empty() ? "" : ", ") + std::string(t.name);
  }
  throw InputError("flow.scheme: unknown scheme '" + text + "'; expected one of " + names);
}

const char* xz_scheme_name(XzScheme scheme) {
  return xz_scheme_traits(scheme).name;
}

double interpolation_transfer(XzScheme scheme, double theta) {
  return xz_scheme_traits(scheme).transfer(theta);
}

double modified_wavenumber(XzScheme scheme, double theta) {
  return xz_scheme_traits(scheme).wavenumber(theta);
}

AxisOperators::AxisOperators(XzScheme scheme, int n, double h, const std::vector<int>& indices) {
  const std::size_t m = indices.size();
  to_centre.resize(m);
  to_face.resize(m);
  d_to_centre.resize(m);
  d_to_face.resize(m);
  second.resize(m);
  kept.resize(m);
  const std::complex<double> i1(0.0, 1.0);
  const bool dealias = xz_scheme_traits(scheme).two_thirds_rule;
  for (std::size_t q = 0; q < m; ++q) {
    const int k = indices[q] <= n / 2 ? indices[q] : indices[q] - n;
    const double theta = 2.0 * M_PI * k / n;
    const double t = interpolation_transfer(scheme, theta);
    const double kp = modified_wavenumber(scheme, theta) / h;
    const std::complex<double> half = std::polar(1.0, 0.5 * theta);
    to_centre[q] = half * t;
    to_face[q] = std::conj(half) * t;
    d_to_centre[q] = half * i1 * kp;
    d_to_face[q] = std::conj(half) * i1 * kp;
    if (n % 2 == 0 && 2 * std::abs(k) == n) {
      for (auto* op : {&to_centre[q], &to_face[q], &d_to_centre[q], &d_to_face[q]})
        *op = op->real();
    }
    second[q] = (d_to_face[q] * d_to_centre[q]).real();
    kept[q] = !dealias || 3 * std::abs(k) < n;
  }
  for (int k = 0; k <= n / 2; ++k) {
    if (dealias && 3 * k >= n) break;
    const double kp = modified_wavenumber(scheme, 2.0 * M_PI * k / n) / h;
    max_second = std::max(max_second, kp * kp);
  }
}

} // namespace salto
