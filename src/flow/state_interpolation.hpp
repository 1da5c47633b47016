#pragma once
// A developed flow carried onto another grid: the velocity of a checkpoint of
// the same box (any nx, ny, nz, any wall stretching), interpolated onto this
// flow's staggered grid and made divergence-free by one projection. It lets a
// costly LES start from turbulence developed cheaply on a coarse grid: the
// large scales are kept, the small ones regrow within a few eddy turnovers.
#include <string>

#include "flow/channel_flow.hpp"

namespace salto {

// Trilinear in x, y and z (periodic in x and z; in y the wall values are the
// no-slip zero, or the nearest value at a free-slip wall). Takes the
// checkpoint's time and mean driving, not its statistics. Throws InputError
// naming the file if it is not a checkpoint or is for another box.
void interpolate_checkpoint(const std::string& path, ChannelFlow& flow);

} // namespace salto
