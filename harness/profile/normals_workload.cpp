// `weft profile normals`: covariance-method integral-image normals of the frame's organized cloud with PCL's
// default window (seed 000 §5), the first half of dense FINDDD.
#include <memory>

#include "frame_cloud.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/normals.hpp"

namespace weft::harness {

Workload normals_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  auto cloud = std::make_shared<OrganizedCloud>(profile_cloud(depth));
  auto out = std::make_shared<Image<float>>(depth.width, depth.height, normals::normal_planes);
  const normals::NormalParams params;
  Workload workload;
  workload.iteration = [cloud, out, params, ctx] { normals::compute(*cloud, params, out->view(), ctx); };
  workload.pixels = static_cast<double>(depth.pixel_count());
  workload.bytes =
      workload.pixels * sizeof(float) * (3 + normals::normal_planes);  // x, y, z in; nx, ny, nz, curvature out
  return workload;
}

}  // namespace weft::harness
