// Depth frame → organized cloud, the first step of every perception stage that works in 3D.
#include "weft/engine/perception/depth_frame.hpp"

namespace weft::engine {

OrganizedCloud to_cloud(const DepthFrame& frame) {
  return backproject(frame.depth.view(), frame.camera, frame.depth_scale_m);
}

}  // namespace weft::engine
