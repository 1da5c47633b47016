#pragma once
// An OpenFOAM LES of the channel as replay snapshots: the time directories of
// a case on a structured channel mesh (uniform and periodic in x and z, walls
// at y = 0 and 2h), with ASCII velocity `U` in each and the cell centres `C`
// (postProcess -func writeCellCentres) in one of them. Velocities are mapped
// trilinearly onto salto's staggered grid (zero at no-slip walls) and scaled
// to channel units with the flow's u_tau and h: u/u_tau, t u_tau/h.
#include <mpi.h>

#include <string>
#include <vector>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/grid_transfer.hpp"

namespace salto {

// True for a folder that looks like an OpenFOAM case (system/controlDict).
bool is_openfoam_case(const std::string& path);

// The internalField of an ASCII OpenFOAM volVectorField, (x, y, z) per cell;
// throws InputError naming the file when it is missing, binary, uniform or
// malformed.
std::vector<double> read_openfoam_vectors(const std::string& path);

class OpenFoamChannel {
public:
  // Throws InputError naming the file or folder on missing, malformed or
  // mismatched input (another box than the grid's, a mesh that is not a
  // structured channel).
  OpenFoamChannel(const std::string& case_dir, const ChannelGrid& g, double u_tau, double h);

  [[nodiscard]] const std::vector<double>& times() const { return times_; } // h/u_tau
  // Time directory n's velocity onto the grid, then the wall ghosts and halos.
  void read(std::size_t n, WallCondition bottom, WallCondition top, MPI_Comm comm,
            FlowState& s) const;

private:
  // The structured mesh of the cell centres in `centres`: its levels, their
  // place in salto's box, and each cell's structured index.
  void map_mesh(const std::string& centres, const ChannelGrid& g);
  const ChannelGrid& g_;
  double u_tau_, h_;
  std::vector<std::string> dirs_;
  std::vector<double> times_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<double> y_centres_;  // channel units
  std::vector<std::size_t> place_; // cell -> structured index (k ny + j) nx + i
};

} // namespace salto
