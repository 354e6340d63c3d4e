// Loading the Table 2 frame and its normals (finddd_frame.hpp).
#include "weft/harness/common/finddd_frame.hpp"

#include "weft/harness/common/depth_input.hpp"
#include "weft/kernels/normals.hpp"

namespace weft::harness {

engine::DepthFrame load_depth_frame(const std::string& path, int width, int height, std::string* description) {
  DepthInput input = load_depth_input(path, width, height, 1);
  engine::DepthFrame frame;
  frame.depth = std::move(input.depth);
  frame.depth_scale_m = 0.001;  // CloPeMa's and the generated frames' depth is in millimetres
  frame.camera.width = frame.depth.width();
  frame.camera.height = frame.depth.height();
  frame.camera.cx = frame.depth.width() / 2.0;
  frame.camera.cy = frame.depth.height() / 2.0;
  if (description != nullptr) *description = input.description;
  return frame;
}

NormalFrame normal_frame(const engine::DepthFrame& frame, const ExecutionContext& ctx) {
  NormalFrame out;
  out.cloud = engine::to_cloud(frame);
  out.normals = normals::compute(out.cloud, normals::NormalParams{}, ctx);
  for (int v = 0; v < out.normals.height(); ++v) {
    for (int u = 0; u < out.normals.width(); ++u)
      out.points_with_normal += normals::has_normal(out.normals.view(), u, v);
  }
  return out;
}

const NormalFrame& table2_frame() {
  static const NormalFrame frame = [] {
    std::string description;
    NormalFrame f = normal_frame(load_depth_frame("", table2_width, table2_height, &description));
    f.description = description;
    return f;
  }();
  return frame;
}

}  // namespace weft::harness
