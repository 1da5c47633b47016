#pragma once
// Error kinds that map to the documented exit codes of `salto`.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace salto {

// Bad input: unknown key, wrong type, value out of range, missing file (exit 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// NaN or blow-up detected during a run (exit 3).
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A number as a message reads: 6 significant digits, never 300 of them.
inline std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

} // namespace salto
