#pragma once
// Checkpoints (written to a temporary name, then renamed, so a crash never
// leaves a broken one) and field snapshots as HDF5 + XDMF for ParaView.
#include <string>

#include "flow/channel_flow.hpp"
#include "flow/statistics.hpp"

namespace salto {

void write_checkpoint(const std::string& path, const ChannelFlow& flow, FlowStatistics& stats);
// Throws InputError if the file is missing, unreadable or for another grid.
void read_checkpoint(const std::string& path, ChannelFlow& flow, FlowStatistics& stats);

// Velocity (at cell centres), pressure and nu_t on the cell-centre grid.
void write_fields(const std::string& h5_path, const std::string& xdmf_path,
                  const ChannelFlow& flow);

} // namespace salto
