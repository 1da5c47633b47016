#pragma once
// The discrete divergence D (cell centres) and gradient G (velocity faces) of
// the MAC grid; L = D G is the pressure operator, so u - dt G phi with
// L phi = D u / dt is divergence-free to round-off.
#include "core/grid.hpp"
#include "flow/flow_state.hpp"

namespace salto {

// out(i,j,k) = D(u,v,w) * scale at cell centres (interior).
void divergence(const ChannelGrid& g, const FlowState& s, double scale, Field3& out);
// u -= dt G phi (phi's x and z ghosts must be filled); wall faces are untouched.
void subtract_gradient(const ChannelGrid& g, const Field3& phi, double dt, FlowState& s);
// max |D u| over the whole grid.
double max_abs_divergence(const ChannelGrid& g, const FlowState& s, MPI_Comm comm);
// max |f| over the interior cells of every rank.
double max_abs_interior(const ChannelGrid& g, const Field3& f, MPI_Comm comm);

} // namespace salto
