#pragma once
// A scene checked as physics, beyond each key's range: where the grains start
// against the flow's domain (refused, exit 2, naming the key and both
// numbers), and what runs but cannot be what was meant (a warning with the
// numbers): grains released after the run ends, a bed stress below the
// threshold of motion, a particle step longer than the grains' response time,
// a top-level particle key that every group overrides.
#include "app/run_support.hpp"

namespace salto {

// Throws InputError for a scene whose grains cannot start where it puts them;
// prints the warnings on the root rank.
void check_scene_physics(const PreparedRun& run);

// A grain's response time to the fluid, d/u*: its inertia over the drag's
// K at the still-water settling speed (where Stokes drag is far off).
double grain_response_time(const ParticleParams& p);

} // namespace salto
