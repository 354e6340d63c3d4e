// `weft profile arf`: dense Active Random Forest traversal (seed 002 §IV) of a depth frame, every pixel
// down a 100-tree forest of depth ≤ 20, the size of the target (≤ 20 ms for 320×240).
#include <cmath>
#include <limits>
#include <memory>

#include "weft/engine/recognition/mean_curvature.hpp"
#include "weft/harness/check/arf_cases.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/arf.hpp"

namespace weft::harness {
namespace {

// A Kinect-class focal length (525 px at 640 columns), scaled to the frame's width.
float focal_px(int width) { return 525.0f * static_cast<float>(width) / 640.0f; }

// The depth and mean-curvature planes; a missing reading (0 mm) is NaN, as the curvature channel expects.
Image<float> view_channels(ConstImageView<std::uint16_t> depth) {
  Image<float> metres = depth_metres(depth);
  for (int y = 0; y < metres.height(); ++y) {
    for (int x = 0; x < metres.width(); ++x) {
      float& d = metres.view().at(x, y);
      if (d == 0.0f) d = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return engine::arf_view_channels(ConstImageView<float>(metres.view()), focal_px(depth.width));
}

// A seeded random forest of the target's size: 100 dense-mode trees, no leaf deeper than 20.
arf::Forest profile_forest() {
  CaseRandom random(8);
  RandomForestShape shape;
  shape.trees = 100;
  shape.max_depth = 20;
  shape.dense = true;
  return random_forest(random, shape);
}

}  // namespace

Workload arf_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto view = std::make_shared<Image<float>>(view_channels(depth));
  auto forest = std::make_shared<arf::ValidForest>(profile_forest());
  auto leaves = std::make_shared<Image<std::int32_t>>(depth.width, depth.height, forest->trees());
  Workload workload;
  workload.iteration = [view, forest, leaves, ctx] {
    arf::traverse_dense(*forest, ConstImageView<float>(view->view()), leaves->view(), ctx);
  };
  workload.pixels = static_cast<double>(depth.pixel_count()) * arf::channel_count;
  workload.bytes = workload.pixels * sizeof(float) +
                   static_cast<double>(forest->forest().nodes.size() * sizeof(arf::Node)) +
                   static_cast<double>(leaves->view().pixel_count()) * forest->trees() * sizeof(std::int32_t);
  return workload;
}

}  // namespace weft::harness
