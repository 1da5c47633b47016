// Fuzz target: the case reader. Input = case-file text, then optionally a NUL
// byte and --set overrides, one KEY=VALUE per line. Every input must either
// load (and yield a particle setup, a grid and a sweep) or be refused with an
// InputError; anything else (another exception, a crash, a hang) is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/case_file.hpp"
#include "core/errors.hpp"
#include "flow/channel_flow.hpp"
#include "particles/particle_setup.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string text = input.substr(0, split);
  std::vector<std::string> overrides;
  if (split != std::string::npos) {
    std::size_t at = split + 1;
    while (at < input.size()) {
      const std::size_t end = std::min(input.find('\n', at), input.size());
      overrides.push_back(input.substr(at, end - at));
      at = end + 1;
    }
  }
  try {
    const salto::CaseFile scene = salto::CaseFile::from_string(text, "<fuzz>", overrides);
    (void)salto::particle_setup_from_case(scene);
    (void)salto::flow_params_from_case(scene);
    (void)salto::grid_spec_from_case(scene);
    (void)scene.sweep_entries();
  } catch (const salto::InputError&) {
    // refused with a message: the wanted outcome for bad input
  }
  return 0;
}
