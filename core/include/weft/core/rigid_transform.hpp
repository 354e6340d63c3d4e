// A rigid motion x ↦ R·x + t, the pose that ICP estimates.
#pragma once

#include <Eigen/Core>

namespace weft {

struct RigidTransform {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();  // metres
};

}  // namespace weft
