// Synthetic organized clouds for the normals cross-check, unit and peer tests: smooth and wrinkled surfaces
// seen by a pinhole camera, with sensor-like noise, NaN holes and depth discontinuities. Seeded.
#pragma once

#include <string>

#include "weft/core/camera.hpp"
#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {

// A depth map z(u, v) in metres back-projected through `camera`; NaN depth is a missing point.
template <class DepthFn>
OrganizedCloud cloud_from_depth(int width, int height, const CameraIntrinsics& camera, DepthFn depth) {
  OrganizedCloud cloud(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double z = depth(u, v);
      if (!(z == z)) continue;
      cloud.x.at(u, v) = static_cast<float>((u - camera.cx) * z / camera.fx);
      cloud.y.at(u, v) = static_cast<float>((v - camera.cy) * z / camera.fy);
      cloud.z.at(u, v) = static_cast<float>(z);
    }
  }
  return cloud;
}

// A cloth lying over a table about `distance_m` from the camera: folds (Gaussian ridges of 1–3 cm) and small
// wrinkles on a tilted plane, seen through the Kinect intrinsics scaled to width×height.
OrganizedCloud wrinkled_cloth(int width, int height, std::uint64_t seed, double distance_m = 1.0);

// One random cross-check case: a surface, its noise and holes, and normal parameters; `description` says
// which, so a failure can be reproduced by eye.
struct NormalCase {
  OrganizedCloud cloud;
  normals::NormalParams params;
  std::string description;
};
NormalCase random_normal_case(CaseRandom& random, int index);

}  // namespace weft::harness
