#include "particles/particle_params.hpp"

#include <utility>

#include "core/errors.hpp"

namespace salto {

namespace {
const std::pair<const char*, Force> kForceNames[] = {
    {"weight", Force::Weight},
    {"drag", Force::Drag},
    {"lift", Force::Lift},
    {"basset", Force::Basset},
    {"magnus", Force::Magnus},
    {"added_mass", Force::AddedMass},
    {"fluid_acceleration", Force::FluidAcceleration},
};
} // namespace

ForceSet ForceSet::from_names(const std::vector<std::string>& names) {
  ForceSet set;
  for (const auto& n : names) {
    bool found = false;
    for (const auto& [name, f] : kForceNames)
      if (n == name) {
        set.add(f);
        found = true;
      }
    if (!found) throw InputError("particles.forces: unknown force '" + n + "'");
  }
  return set;
}

std::vector<std::string> ForceSet::names() const {
  std::vector<std::string> out;
  for (const auto& [name, f] : kForceNames)
    if (has(f)) out.emplace_back(name);
  return out;
}

} // namespace salto
