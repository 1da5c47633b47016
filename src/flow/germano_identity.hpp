#pragma once
// The Germano identity of the dynamic Smagorinsky model (Germano et al. 1991,
// Lilly 1992), summed over each wall-parallel plane: the resolved stress
//   L_ij = (u_i u_j)^ - u_i^ u_j^
// against the Smagorinsky stresses' difference between the test and the grid
// scale per unit coefficient,
//   M_ij = 2 Delta^2 ((|S| S_ij)^ - a^2 |S^| S_ij^),
// with ^ the [1/4 1/2 1/4] test filter in x and z, a^2 = (test width / grid
// width)^2 and Delta^2 = (dx dy dz)^(2/3) of the row. C(y) = <L:M> / <M:M>.
//
// The filter is separable: each of the 21 filtered quantities (u_i, u_i u_j,
// S_ij, |S| S_ij) is filtered along x once per row and the three rows k - 1,
// k, k + 1 are combined along z, where the direct 3 x 3 stencil read 10
// fields at 9 points for every cell.
#include <array>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

// sums[2 j] += the sum of L:M over this rank's cells of row j, sums[2 j + 1]
// of M:M. u: the cell-centred velocity; s: the centred strain (11 22 33 12
// 13 23); mag: |S|; halos one cell deep in x and z filled.
void germano_plane_sums(const ChannelGrid& g, const std::array<Field3, 3>& u,
                        const std::array<Field3, 6>& s, const Field3& mag, double a2,
                        std::vector<double>& sums);

} // namespace salto
