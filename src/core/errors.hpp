#pragma once
// Error kinds that map to the documented exit codes of `salto`.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace salto {

// Bad input: unknown key, wrong type, value out of range, missing file (exit 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// NaN or blow-up detected during a run (exit 3). `step_key`: the case key
// whose smaller value is the remedy ("" when the flow's own step).
struct NumericalError : std::runtime_error {
  explicit NumericalError(const std::string& what, std::string step = "")
      : std::runtime_error(what), step_key(std::move(step)) {}
  std::string step_key;
};

// A file of the run could not be written: a full disk, a file-size limit, a
// folder removed under the run (exit 4). The file it names is left as it was
// before the write began (a checkpoint is written beside it and renamed).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the C library says of the last failed call, or of none ("").
inline std::string system_reason() {
  return errno != 0 ? std::strerror(errno) : "";
}

// A number as a message reads: 6 significant digits, never 300 of them.
inline std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

} // namespace salto
