// A depth frame as the perception stages receive it: raw sensor values, their scale and the camera.
#pragma once

#include <cstdint>

#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::engine {

struct DepthFrame {
  Image<std::uint16_t> depth;    // raw sensor units; 0 = no reading
  double depth_scale_m = 0.001;  // metres per unit: 0.001 for Kinect/Xtion mm, 1/5000 for TUM's PNGs
  CameraIntrinsics camera;
};

// The frame's organized cloud (NaN where the sensor had no reading).
OrganizedCloud to_cloud(const DepthFrame& frame);

}  // namespace weft::engine
