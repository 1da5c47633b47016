#pragma once
// The small fixed-size algebra of the particle kernels.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace salto {
using Vec3 = Eigen::Vector3d;
} // namespace salto
