#include "flow/xz_scheme.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace salto {

XzScheme xz_scheme_from_text(const std::string& text) {
  if (text == "fd2") return XzScheme::Fd2;
  if (text == "spectral") return XzScheme::Spectral;
  if (text == "compact6") return XzScheme::Compact6;
  throw InputError("flow.scheme: unknown scheme '" + text +
                   "'; expected fd2, spectral or compact6");
}

const char* xz_scheme_name(XzScheme scheme) {
  switch (scheme) {
  case XzScheme::Fd2:
    return "fd2";
  case XzScheme::Spectral:
    return "spectral";
  case XzScheme::Compact6:
    return "compact6";
  }
  return "fd2";
}

double interpolation_transfer(XzScheme scheme, double theta) {
  switch (scheme) {
  case XzScheme::Fd2:
    return std::cos(0.5 * theta);
  case XzScheme::Spectral:
    return 1.0;
  case XzScheme::Compact6: // Lele (1992), appendix C: midpoint interpolation, alpha = 3/10
    return (1.5 * std::cos(0.5 * theta) + 0.1 * std::cos(1.5 * theta)) /
           (1.0 + 0.6 * std::cos(theta));
  }
  return 1.0;
}

double modified_wavenumber(XzScheme scheme, double theta) {
  switch (scheme) {
  case XzScheme::Fd2:
    return 2.0 * std::sin(0.5 * theta);
  case XzScheme::Spectral:
    return theta;
  case XzScheme::Compact6: { // Lele (1992), appendix B: midpoint derivative, alpha = 9/62
    const double a = 63.0 / 62.0, b = 17.0 / 62.0, alpha = 9.0 / 62.0;
    return (2.0 * a * std::sin(0.5 * theta) + (2.0 * b / 3.0) * std::sin(1.5 * theta)) /
           (1.0 + 2.0 * alpha * std::cos(theta));
  }
  }
  return theta;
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
    kept[q] = scheme != XzScheme::Spectral || 3 * std::abs(k) < n;
  }
  for (int k = 0; k <= n / 2; ++k) {
    if (scheme == XzScheme::Spectral && 3 * k >= n) break;
    const double kp = modified_wavenumber(scheme, 2.0 * M_PI * k / n) / h;
    max_second = std::max(max_second, kp * kp);
  }
}

} // namespace salto
