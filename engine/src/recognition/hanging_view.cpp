// The held garment cut out of a depth frame (hanging_view.hpp).
#include "weft/engine/recognition/hanging_view.hpp"

#include <algorithm>
#include <limits>

#include "weft/engine/recognition/mean_curvature.hpp"

namespace weft::engine {

HangingView hanging_view(const DepthFrame& frame, const TablePlane& table, const Eigen::Vector3f& gripper,
                         const HangingViewParams& params) {
  const OrganizedCloud cloud = to_cloud(frame);
  const Eigen::Vector3f up(table.nx, table.ny, table.nz);  // towards the camera, which is above the table
  Image<float> depth(cloud.width(), cloud.height(), 1, std::numeric_limits<float>::quiet_NaN());
  HangingView view;
  int x0 = cloud.width(), y0 = cloud.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < cloud.height(); ++y) {
    for (int x = 0; x < cloud.width(); ++x) {
      const Eigen::Vector3f p(cloud.x.at(x, y), cloud.y.at(x, y), cloud.z.at(x, y));
      if (!p.allFinite() || !(table.distance(p.x(), p.y(), p.z()) > params.min_height_m)) continue;
      const Eigen::Vector3f off = p - gripper;
      if ((off - off.dot(up) * up).norm() > params.max_radius_m) continue;
      depth.at(x, y) = p.z();
      view.cloth.push_back(p);
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  view.channels = arf_view_channels(depth.view(), static_cast<float>(frame.camera.fx));
  view.box = x1 < 0 ? arf::GarmentBox{0, 0, 0, 0} : arf::GarmentBox{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  return view;
}

}  // namespace weft::engine
