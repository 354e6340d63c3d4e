// `weft profile ridge`: the multiscale ridge filter (default scales and pyramid, seed 002 §III-A) of the frame
// turned upside down into a height map, as the pile pick-up stage filters it.
#include <memory>

#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/ridge.hpp"

namespace weft::harness {

Workload ridge_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto height = std::make_shared<Image<float>>(depth_heights(depth));
  auto maps = std::make_shared<Image<float>>(depth.width, depth.height, ridge::plane_count);
  const ridge::Params params;
  Workload workload;
  workload.iteration = [height, maps, params, ctx] {
    ridge::filter(ConstImageView<float>(height->view()), maps->view(), params, ctx);
  };
  workload.pixels = static_cast<double>(depth.pixel_count());
  workload.bytes = workload.pixels * sizeof(float) * (1 + ridge::plane_count);  // heights in, four planes out
  return workload;
}

}  // namespace weft::harness
