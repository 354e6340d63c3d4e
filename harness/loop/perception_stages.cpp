// The perception stages that exist today, as `weft loop` runs them (perception_loop.hpp). Each is named as
// its entry in bench_results/latency_budgets.json.
#include "weft/harness/depth_input.hpp"
#include "weft/engine/pile_pickup.hpp"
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

// The whole pick-up grasp selection of seed 002 §III on a depth-only frame (segments from the height map).
void pile_grasp_point(const engine::DepthFrame& frame) {
  const engine::PileGraspSelection selection = engine::select_pile_grasps(frame, ConstImageView<float>{});
  static_cast<void>(selection);
}

}  // namespace

std::vector<PerceptionStage> perception_stages() {
  return {{"depth_to_cloud", depth_to_cloud}, {"depth_integral", depth_integral},
          {"pile_grasp_point", pile_grasp_point}};
}

}  // namespace weft::harness
