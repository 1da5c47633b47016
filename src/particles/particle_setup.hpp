#pragma once
// Builds the particle model's setup from a scene.
#include "core/case_file.hpp"
#include "particles/particle_system.hpp"

namespace salto {

ParticleRunSetup particle_setup_from_case(const CaseFile& c);

} // namespace salto
