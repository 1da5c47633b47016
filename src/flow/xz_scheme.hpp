#pragma once
// The discretisation of the periodic directions x and z (key flow.scheme), as
// Fourier multipliers on the staggered grid. A face sits at x_i = i h, a
// centre at x_i + h/2; with theta = kappa h, every operator between the two
// is a shift by half a cell times a transfer function:
//   face -> centre value       e^{+i theta/2} T(theta)
//   face -> centre derivative  e^{+i theta/2} i k'(theta)
//   centre -> face             the same with e^{-i theta/2}
//   second derivative          -k'(theta)^2 (the product of the two derivatives)
// fd2:      T = cos(theta/2), k' h = 2 sin(theta/2) (the fd2 stencils, exactly);
// spectral: T = 1, k' = kappa, and the 2/3 rule: modes with 3|k| >= N removed
//           from the velocity at every projection (Orszag 1971);
// compact6: Lele's (1992) staggered sixth-order compact interpolation
//           (alpha 3/10, a 3/2, b 1/10) and first derivative (alpha 9/62,
//           a 63/62, b 17/62). On a periodic uniform grid the cyclic
//           tridiagonal systems are diagonal in Fourier space, so applying
//           the transfer functions equals solving them, to round-off.
// At an even grid's Nyquist mode only the real part of a multiplier is kept
// (the mode is its own conjugate; a real field needs a real multiplier).
#include <complex>
#include <string>
#include <vector>

namespace salto {

enum class XzScheme { Fd2, Spectral, Compact6 };

// What a scheme is, in one row of one table: its name in the case file, its
// transfer function T and modified wavenumber k' h at theta, and its
// dealiasing rule. Everything else reads the table (the case schema's
// flow.scheme choices are held to its names by a test).
struct XzSchemeTraits {
  XzScheme scheme;
  const char* name;
  double (*transfer)(double theta);
  double (*wavenumber)(double theta);
  bool two_thirds_rule; // modes with 3|k| >= N removed from the velocity at each projection
};
const std::vector<XzSchemeTraits>& xz_scheme_table();
const XzSchemeTraits& xz_scheme_traits(XzScheme scheme);

XzScheme xz_scheme_from_text(const std::string& text);
const char* xz_scheme_name(XzScheme scheme);

// The transfer function T and modified wavenumber k' h of a scheme at theta.
double interpolation_transfer(XzScheme scheme, double theta);
double modified_wavenumber(XzScheme scheme, double theta);

// The operators along one periodic axis of n cells of width h, for the
// wavenumber indices given (FFT order: index q means q for q <= n/2, else q - n).
struct AxisOperators {
  AxisOperators(XzScheme scheme, int n, double h, const std::vector<int>& indices);
  std::vector<std::complex<double>> to_centre, to_face, d_to_centre, d_to_face;
  std::vector<double> second; // -k'^2
  std::vector<char> kept;     // 0 where the 2/3 rule removes the mode
  double max_second = 0.0;    // max k'^2 over the modes kept, on any rank
};

} // namespace salto
