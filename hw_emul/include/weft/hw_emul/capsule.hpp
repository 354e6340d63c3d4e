// A rigid obstacle for the cloth and the cameras: every point within `radius_m` of the segment a–b. Hooks,
// the hat-stand's pole and knob, and a brush are capsules.
#pragma once

#include <Eigen/Core>

namespace weft::hw_emul {

struct Capsule {
  Eigen::Vector3f a{0, 0, 0}, b{0, 0, 0};  // world frame, metres
  float radius_m = 0.01f;
};

}  // namespace weft::hw_emul
