#pragma once
// Keys a scene sets that nothing it simulates reads: a key of the LES in a
// replay or a log-law run, a force's coefficient when the force is left out,
// the Smagorinsky constant under WALE, any particles.* key of a scene without
// grains. Set to its default such a key is harmless; set to anything else it
// tells of a wish the run does not fulfil, so `salto check` and `salto run`
// warn about each one, naming why. They warn rather than refuse: one case
// file serves several modes (a replay of an LES case, the thesis scene with
// --set flow.mode), and refusing would break such scenes. The rule and its
// list are in docs/user-guide.md ("Keys a scene leaves out").
#include <string>
#include <vector>

#include "app/run_support.hpp"

namespace salto {

struct InertKey {
  std::string key; // dotted, as in the case file; a group's as particles.KEY (group NAME)
  std::string why; // what leaves it out, e.g. "in a replay (flow.mode = \"replay\")"
};

// Every key of the run's scene and groups set to other than its default and
// left out of the computation.
std::vector<InertKey> inert_keys(const PreparedRun& run);

// One warning line per reason, on the root's stderr; nothing when none.
void warn_inert_keys(const PreparedRun& run);

} // namespace salto
