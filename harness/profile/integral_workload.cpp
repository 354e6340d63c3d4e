// `weft profile integral`: the integral image of the depth in metres, float -> double, as normals use it
// (seed 000 §5: integral images make every box sum of the normal estimate four lookups).
#include <memory>

#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/integral.hpp"

namespace weft::harness {

Workload integral_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto input = std::make_shared<Image<float>>(depth_metres(depth));
  auto table = std::make_shared<Image<double>>(depth.width + 1, depth.height + 1);
  Workload workload;
  workload.iteration = [input, table, ctx] {
    integral::compute(ConstImageView<float>(input->view()), table->view(), ctx);
  };
  workload.pixels = static_cast<double>(depth.pixel_count());
  workload.bytes =
      workload.pixels * sizeof(float) + static_cast<double>(table->width()) * table->height() * sizeof(double);
  return workload;
}

}  // namespace weft::harness
