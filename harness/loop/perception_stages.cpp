// The perception stages that exist today, as `weft loop` runs them (perception_loop.hpp). Each is named as
// its entry in bench_results/latency_budgets.json.
#include "weft/harness/depth_input.hpp"
#include "weft/harness/finddd_frame.hpp"
#include "weft/harness/perception_loop.hpp"
#include "weft/kernels/finddd.hpp"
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

// Seed 000 Table 2's work on a frame less its disk I/O: covariance normals, then dense FINDDD (s = 43, 4×4).
void finddd_dense(const engine::DepthFrame& frame, int orientation_bins) {
  const NormalFrame normals = normal_frame(frame);
  finddd::Params params;
  params.orientation_bins = orientation_bins;
  const finddd::DescriptorImage descriptors = finddd::compute_dense(normals.normals.view(), params);
  static_cast<void>(descriptors);
}

void finddd_dense_o13(const engine::DepthFrame& frame) { finddd_dense(frame, 13); }
void finddd_dense_o41(const engine::DepthFrame& frame) { finddd_dense(frame, 41); }

}  // namespace

std::vector<PerceptionStage> perception_stages() {
  return {{"depth_to_cloud", depth_to_cloud},
          {"depth_integral", depth_integral},
          {"finddd_dense_o13", finddd_dense_o13},
          {"finddd_dense_o41", finddd_dense_o41}};
}

}  // namespace weft::harness
