// The frame seed 000's Table 2 is timed on, as weft reproduces it: one 640×480 depth frame (the CloPeMa polo
// shirt cloD01158.png, or a generated frame when the data folder is absent), its organized cloud and its
// covariance normals (PCL's default window). FINDDD, PCL's FPFH/SHOT and the loop stages all start from it.
#pragma once

#include <string>

#include "weft/core/image.hpp"
#include "weft/core/point_cloud.hpp"
#include "weft/engine/perception/depth_frame.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::harness {

struct NormalFrame {
  std::string description;  // where the depth came from
  OrganizedCloud cloud;
  Image<float> normals;  // normals::normal_planes planes, NaN where no normal
  int points_with_normal = 0;
};

// A 16-bit millimetre depth PNG as a depth frame (Kinect focal length, principal point at the centre):
// load_depth_input's rules (empty `path`: the CloPeMa frame, or a generated one when it is absent; width and
// height > 0 resample to that size).
engine::DepthFrame load_depth_frame(const std::string& path, int width, int height, std::string* description = nullptr);

// Its cloud and normals (normals::compute with default parameters in the backend ctx picks).
NormalFrame normal_frame(const engine::DepthFrame& frame, const ExecutionContext& ctx = {});

// The Table 2 frame (table2_width × table2_height), loaded and computed once per process, on first use.
inline constexpr int table2_width = 640, table2_height = 480;
const NormalFrame& table2_frame();

}  // namespace weft::harness
