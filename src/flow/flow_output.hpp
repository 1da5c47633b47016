#pragma once
// Checkpoints (written to a temporary name, then renamed, so a crash never
// leaves a broken one) and field snapshots as HDF5 + XDMF for ParaView.
#include <functional>
#include <string>

#include "core/hdf5_file.hpp"
#include "flow/channel_flow.hpp"
#include "flow/statistics.hpp"

namespace salto {

// `more` writes the rest of the run's state (its grains) into the same file.
void write_checkpoint(const std::string& path, const ChannelFlow& flow, FlowStatistics& stats,
                      const std::function<void(H5File&)>& more = {});
// Throws InputError if the file is missing, unreadable or for another grid.
void read_checkpoint(const std::string& path, ChannelFlow& flow, FlowStatistics& stats);

// Velocity (at cell centres), pressure and nu_t on the cell-centre grid.
void write_fields(const std::string& h5_path, const std::string& xdmf_path,
                  const ChannelFlow& flow);

} // namespace salto
