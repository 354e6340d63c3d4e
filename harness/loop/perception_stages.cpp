// The perception stages that exist today, as `weft loop` runs them (perception_loop.hpp). Each is named as
// its entry in bench_results/latency_budgets.json.
#include <cmath>
#include <limits>

#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/engine/pickup/pile_pickup.hpp"
#include "weft/engine/recognition/arf_inference.hpp"
#include "weft/engine/recognition/mean_curvature.hpp"
#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/loop/perception_loop.hpp"
#include "weft/kernels/finddd.hpp"
#include "weft/kernels/integral.hpp"
#include "weft/kernels/normals.hpp"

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

// Buffers kept from frame to frame, as a robot's perception loop keeps them: a fresh descriptor image
// (255 MB for o = 13, 805 MB for o = 41) per frame is mmap'd anew and its first-touch page faults, not
// FINDDD, then dominate the stage on this VM.
struct FindddBuffers {
  Image<float> normals;
  Image<float> descriptors;
  Image<std::uint8_t> valid;
};

template <class T>
void ensure_size(Image<T>& image, int width, int height, int planes) {
  if (image.width() != width || image.height() != height || image.planes() != planes) {
    image = Image<T>(width, height, planes);
  }
}

// Seed 000 Table 2's work on a frame less its disk I/O: covariance normals, then dense FINDDD (s = 43, 4×4).
void finddd_dense(const engine::DepthFrame& frame, int orientation_bins, FindddBuffers& buffers) {
  const OrganizedCloud cloud = engine::to_cloud(frame);
  const int w = cloud.width(), h = cloud.height();
  finddd::Params params;
  params.orientation_bins = orientation_bins;
  ensure_size(buffers.normals, w, h, normals::normal_planes);
  ensure_size(buffers.descriptors, w, h, params.descriptor_length());
  ensure_size(buffers.valid, w, h, 1);
  normals::compute(cloud, normals::NormalParams{}, buffers.normals.view());
  finddd::compute_in_box(buffers.normals.view(), finddd::PixelBox{0, 0, w, h}, params, buffers.descriptors.view(),
                         buffers.valid.view());
}

void finddd_dense_o13(const engine::DepthFrame& frame) {
  static FindddBuffers buffers;
  finddd_dense(frame, 13, buffers);
}

void finddd_dense_o41(const engine::DepthFrame& frame) {
  static FindddBuffers buffers;
  finddd_dense(frame, 41, buffers);
}

// The whole pick-up grasp selection of seed 002 §III on a depth-only frame (segments from the height map).
void pile_grasp_point(const engine::DepthFrame& frame) {
  const engine::PileGraspSelection selection = engine::select_pile_grasps(frame, ConstImageView<float>{});
  static_cast<void>(selection);
}

// Boundary components (seed 004 §IV) of the frame alone (k = 1), the whole image as the region of interest:
// with no gripper in these scenes, the search covers everything, which is the slowest case. Missing readings
// are NaN here, as the stage expects.
void boundary_components(const engine::DepthFrame& frame) {
  Image<float> metres = depth_metres(frame.depth.view(), frame.depth_scale_m);
  for (int y = 0; y < metres.height(); ++y)
    for (int x = 0; x < metres.width(); ++x)
      if (metres.at(x, y) == 0.0f) metres.at(x, y) = NAN;
  const boundary::Detection d =
      boundary::detect(metres.view(), frame.camera, {0, 0, metres.width(), metres.height()}, boundary::Params{});
  static_cast<void>(d);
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
  const engine::ArfEstimate e = engine::infer_single_view(
      f.model, f.forest, [&](int) { return view; }, frame.camera, ExecutionContext::from_environment());
  static_cast<void>(e);
}

}  // namespace

std::vector<PerceptionStage> perception_stages() {
  return {{"depth_to_cloud", depth_to_cloud},        {"depth_integral", depth_integral},
          {"finddd_dense_o13", finddd_dense_o13},    {"finddd_dense_o41", finddd_dense_o41},
          {"pile_grasp_point", pile_grasp_point},    {"boundary_components", boundary_components},
          {"arf_unfolding_view", arf_unfolding_view}};
}

}  // namespace weft::harness
