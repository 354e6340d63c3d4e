// The perception stages that exist today, as `weft loop` runs them (perception_loop.hpp). Each is named as
// its entry in bench_results/latency_budgets.json.
#include <cmath>
#include <limits>

#include "weft/engine/arf_inference.hpp"
#include "weft/engine/mean_curvature.hpp"
#include "weft/harness/arf_dataset.hpp"
#include "weft/harness/depth_input.hpp"
#include "weft/harness/perception_loop.hpp"
#include "weft/kernels/integral.hpp"

namespace weft::harness {
namespace {

void depth_to_cloud(const engine::DepthFrame& frame) {
  const OrganizedCloud cloud = engine::to_cloud(frame);
  static_cast<void>(cloud);
}

// The depth in metres (missing readings as 0), then its float -> double integral image: the first step of
// integral-image normals (seed 000 §5).
void depth_integral(const engine::DepthFrame& frame) {
  const Image<float> metres = depth_metres(frame.depth.view(), frame.depth_scale_m);
  const Image<double> table = integral::compute<double>(metres.view());
  static_cast<void>(table);
}

// The forest the unfolding stage analyses views with: trained once, on first use, on procedural hanging
// garments (weft arf evaluate's defaults at a smaller size), so that first run includes training.
struct UnfoldingForest {
  engine::ArfModel model;
  arf::ValidForest forest;
};

const UnfoldingForest& unfolding_forest() {
  static const UnfoldingForest f = [] {
    ArfDatasetOptions data;
    data.instances_per_class = 4;
    const ArfDataset garments = synthetic_hanging_garments(data);
    engine::ArfTrainingParameters p;
    p.trees = 50;
    p.tests_per_node = 40;
    engine::ArfModel model = engine::train_arf(garments.garments, garments.samples, garments.classes, p);
    arf::ValidForest forest(model.forest);
    return UnfoldingForest{std::move(model), std::move(forest)};
  }();
  return f;
}

// One view's ARF analysis while unfolding (seed 002 §IV-C): the depth and mean-curvature channels, the
// garment's box (every valid pixel: the held garment is what the camera sees), every tree traversed, the
// reached leaves voted into a class, a grasp point and a pose.
void arf_unfolding_view(const engine::DepthFrame& frame) {
  Image<float> metres = depth_metres(frame.depth.view(), frame.depth_scale_m);
  int x0 = metres.width(), y0 = metres.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < metres.height(); ++y) {
    for (int x = 0; x < metres.width(); ++x) {
      float& d = metres.at(x, y);
      if (!(d > 0.0f)) {
        d = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return;
  const Image<float> channels = engine::arf_view_channels(metres.view(), static_cast<float>(frame.camera.fx));
  const UnfoldingForest& f = unfolding_forest();
  const arf::ViewInput view{channels.view(), {x0, y0, x1 - x0 + 1, y1 - y0 + 1}};
  const engine::ArfEstimate e =
      engine::infer_single_view(f.model, f.forest, [&](int) { return view; }, ExecutionContext::from_environment());
  static_cast<void>(e);
}

}  // namespace

std::vector<PerceptionStage> perception_stages() {
  return {{"depth_to_cloud", depth_to_cloud}, {"depth_integral", depth_integral},
          {"arf_unfolding_view", arf_unfolding_view}};
}

}  // namespace weft::harness
