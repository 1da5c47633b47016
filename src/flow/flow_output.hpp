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
// Each rank's FFTW wisdom (xz_transform.hpp), and back before the flow is
// built: a restart on as many ranks plans as the run it continues did. A
// checkpoint without wisdom, or of another rank count, is ignored.
void write_fftw_wisdom(H5File& f, MPI_Comm comm);
void import_checkpoint_wisdom(const std::string& path, MPI_Comm comm);
// Throws InputError if the file is missing, unreadable or for another grid.
void read_checkpoint(const std::string& path, ChannelFlow& flow, FlowStatistics& stats);

// Velocity (at cell centres), pressure and nu_t on the cell-centre grid.
void write_fields(const std::string& h5_path, const std::string& xdmf_path,
                  const ChannelFlow& flow);

} // namespace salto
