// Pinhole camera intrinsics and depth back-projection (the Kinect/Xtion model of the papers).
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft {

struct CameraIntrinsics {
  double fx = 525.0;  // focal lengths in pixels; 525 is the Kinect v1 value PCL's grabber uses
  double fy = 525.0;
  double cx = 320.0;  // principal point in pixels
  double cy = 240.0;
  int width = 640;
  int height = 480;
};

// Checks that the intrinsics describe a real camera (positive focal lengths and size, finite values).
void validate(const CameraIntrinsics& camera);

// Back-projects a depth image into an organized cloud: z = depth · depth_scale_m, x = (u − cx)·z/fx,
// y = (v − cy)·z/fy. A depth of 0 (the sensors' "no reading") becomes a missing (NaN) point.
OrganizedCloud backproject(ConstImageView<std::uint16_t> depth, const CameraIntrinsics& camera, double depth_scale_m);

}  // namespace weft
