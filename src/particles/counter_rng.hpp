#pragma once
// Counter-based random numbers (Random123 Philox4x64): the draw is a pure
// function of (seed, particle id, step, event counter), so results do not
// depend on how particles are spread over MPI ranks or in what order they run.
#include <Random123/philox.h>

#include <array>
#include <cstdint>

namespace salto {

class CounterRng {
public:
  explicit CounterRng(std::uint64_t seed) : seed_(seed) {}
  // Four uniform numbers in [0, 1).
  [[nodiscard]] std::array<double, 4> uniform4(std::uint64_t id, std::uint64_t step,
                                               std::uint64_t counter) const {
    r123::Philox4x64 gen;
    const r123::Philox4x64::ctr_type ctr = {{id, step, counter, 0x5a17}};
    const r123::Philox4x64::key_type key = {{seed_, 0x243F6A8885A308D3ULL}};
    const auto r = gen(ctr, key);
    std::array<double, 4> out{};
    for (int i = 0; i < 4; ++i)
      out[i] = static_cast<double>(r[i] >> 11) * 0x1.0p-53;
    return out;
  }

private:
  std::uint64_t seed_;
};

} // namespace salto
