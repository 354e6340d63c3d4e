#include "frame_cloud.hpp"

#include "weft/engine/perception/depth_frame.hpp"

namespace weft::harness {

OrganizedCloud profile_cloud(ConstImageView<std::uint16_t> depth_mm) {
  engine::DepthFrame frame;
  frame.depth = Image<std::uint16_t>(depth_mm.width, depth_mm.height);
  for (int v = 0; v < depth_mm.height; ++v) {
    for (int u = 0; u < depth_mm.width; ++u) frame.depth.view().at(u, v) = depth_mm.at(u, v);
  }
  frame.camera.width = depth_mm.width;
  frame.camera.height = depth_mm.height;
  frame.camera.cx = 0.5 * depth_mm.width;
  frame.camera.cy = 0.5 * depth_mm.height;
  return engine::to_cloud(frame);
}

}  // namespace weft::harness
