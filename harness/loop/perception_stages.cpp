// The perception stages that exist today, as `weft loop` runs them (perception_loop.hpp). Each is named as
// its entry in bench_results/latency_budgets.json.
#include <cmath>

#include "weft/engine/boundary_component.hpp"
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

// Boundary components (seed 004 §IV) of the frame alone (k = 1), the whole image as the region of interest:
// with no gripper in these scenes, the search covers everything, which is the slowest case. Missing readings
// are NaN here, as the stage expects.
void boundary_components(const engine::DepthFrame& frame) {
  Image<float> metres = depth_metres(frame.depth.view(), frame.depth_scale_m);
  for (int y = 0; y < metres.height(); ++y)
    for (int x = 0; x < metres.width(); ++x)
      if (metres.at(x, y) == 0.0f) metres.at(x, y) = NAN;
  const boundary::Detection d = boundary::detect(metres.view(), frame.camera,
                                                 {0, 0, metres.width(), metres.height()}, boundary::Params{});
  static_cast<void>(d);
}

}  // namespace

std::vector<PerceptionStage> perception_stages() {
  return {{"depth_to_cloud", depth_to_cloud},
          {"depth_integral", depth_integral},
          {"boundary_components", boundary_components}};
}

}  // namespace weft::harness
