#pragma once
// The 3-vector used across Orbita (Eigen, fixed size, no heap).
#include <Eigen/Core>

namespace orbita {
using Vec3 = Eigen::Vector3d;
}  // namespace orbita
