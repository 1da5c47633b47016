#pragma once
// Error kinds that map to the documented exit codes of `salto`.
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

} // namespace salto
