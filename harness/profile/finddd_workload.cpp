// `weft profile finddd`: dense FINDDD (o = 13, s = 43, 4×4 cells; the paper's Table 2 set-up) of the frame's
// normals. The normals are computed once while preparing, so the loop is the descriptor kernel alone.
#include <memory>

#include "frame_cloud.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/finddd.hpp"
#include "weft/kernels/normals.hpp"

namespace weft::harness {

Workload finddd_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto normal_image =
      std::make_shared<Image<float>>(normals::compute(profile_cloud(depth), normals::NormalParams{}, ctx));
  const finddd::Params params;
  Workload workload;
  workload.iteration = [normal_image, params, ctx] {
    const finddd::DescriptorImage image =
        finddd::compute_dense(ConstImageView<float>(normal_image->view()), params, ctx);
    static_cast<void>(image);
  };
  workload.pixels = static_cast<double>(depth.pixel_count());
  // Normals read once; every pixel's descriptor (16·o floats) and validity byte written once.
  workload.bytes =
      workload.pixels * (sizeof(float) * normals::normal_planes + sizeof(float) * params.descriptor_length() + 1);
  return workload;
}

}  // namespace weft::harness
