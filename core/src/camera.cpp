// Depth back-projection; the formula is the one PCL's OpenNI grabber uses, so its clouds are a ground truth.
#include "weft/core/camera.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace weft {

void validate(const CameraIntrinsics& camera) {
  const bool finite =
      std::isfinite(camera.fx) && std::isfinite(camera.fy) && std::isfinite(camera.cx) && std::isfinite(camera.cy);
  require(finite && camera.fx > 0 && camera.fy > 0, ErrorCode::invalid_argument,
          "camera intrinsics need finite, positive focal lengths (fx=" + std::to_string(camera.fx) +
              ", fy=" + std::to_string(camera.fy) + ")");
  require(camera.width > 0 && camera.height > 0, ErrorCode::invalid_argument,
          "camera size " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
}

OrganizedCloud backproject(ConstImageView<std::uint16_t> depth, const CameraIntrinsics& camera, double depth_scale_m) {
  validate(camera);
  require(!depth.empty(), ErrorCode::invalid_argument, "depth image is empty");
  require(depth.width == camera.width && depth.height == camera.height, ErrorCode::size_mismatch,
          "depth image " + describe_size(depth) + " does not match the camera's " + std::to_string(camera.width) + "x" +
              std::to_string(camera.height));
  require(std::isfinite(depth_scale_m) && depth_scale_m > 0, ErrorCode::invalid_argument,
          "depth scale must be positive, got " + std::to_string(depth_scale_m));

  OrganizedCloud cloud(depth.width, depth.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const std::uint16_t raw = depth.at(u, v);
      if (raw == 0) {
        cloud.x.at(u, v) = cloud.y.at(u, v) = cloud.z.at(u, v) = nan;
        continue;
      }
      const float z = static_cast<float>(raw * depth_scale_m);
      cloud.z.at(u, v) = z;
      cloud.x.at(u, v) = static_cast<float>((u - camera.cx) * z / camera.fx);
      cloud.y.at(u, v) = static_cast<float>((v - camera.cy) * z / camera.fy);
    }
  }
  return cloud;
}

}  // namespace weft
