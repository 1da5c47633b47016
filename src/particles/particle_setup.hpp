#pragma once
// The particles.* keys of a scene, read once into the particle model's setup
// and the recorder's parameters.
#include "core/case_file.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace salto {

ParticleRunSetup particle_setup_from_case(const CaseFile& c);
// Throws InputError (naming `origin` and the key) when the grains cannot run.
void check_particle_setup(const ParticleRunSetup& s, const std::string& origin);
RecorderParams recorder_params_from_case(const CaseFile& c);

} // namespace salto
