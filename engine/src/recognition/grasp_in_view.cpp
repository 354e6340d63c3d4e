// ARF's desired grasp point between the camera frame and the garment's box (grasp_in_view.hpp).
#include "weft/engine/recognition/grasp_in_view.hpp"

#include <algorithm>
#include <cmath>

namespace weft::engine {

Eigen::Vector3f grasp_in_view(const Eigen::Vector3f& point, const arf::ViewInput& view,
                              const CameraIntrinsics& camera) {
  const arf::GarmentBox& box = view.garment;
  const double u = camera.fx * point.x() / point.z() + camera.cx, v = camera.fy * point.y() / point.z() + camera.cy;
  const Eigen::Vector2f in_box(static_cast<float>((u - box.x) / std::max(1, box.width)),
                               static_cast<float>((v - box.y) / std::max(1, box.height)));
  const std::optional<Eigen::Vector3f> seen = seen_point_at(in_box, view, camera);
  return {in_box.x(), in_box.y(), seen ? point.z() - seen->z() : 0.0f};
}

std::optional<Eigen::Vector3f> point_in_view(const Eigen::Vector3f& in_view, const arf::ViewInput& view,
                                             const CameraIntrinsics& camera) {
  const std::optional<Eigen::Vector3f> seen = seen_point_at(in_view.head<2>(), view, camera);
  if (!seen || !std::isfinite(in_view.z()) || seen->z() + in_view.z() <= 0) return std::nullopt;
  return Eigen::Vector3f(*seen * ((seen->z() + in_view.z()) / seen->z()));
}

std::optional<Eigen::Vector3f> seen_point_at(const Eigen::Vector2f& in_box, const arf::ViewInput& view,
                                             const CameraIntrinsics& camera) {
  const arf::GarmentBox& box = view.garment;
  const ConstImageView<float>& depth = view.image;  // plane 0: depth in metres
  if (!in_box.allFinite() || depth.empty()) return std::nullopt;
  const long u = std::lround(box.x + in_box.x() * box.width), v = std::lround(box.y + in_box.y() * box.height);
  const long reach = std::max(1, std::max(box.width, box.height) / 4);
  std::optional<Eigen::Vector3f> best;
  long best_d2 = reach * reach + 1;
  const auto consider = [&](long x, long y) {
    if (x < 0 || x >= depth.width) return;
    const float z = depth.at(static_cast<int>(x), static_cast<int>(y));
    const long d2 = (x - u) * (x - u) + (y - v) * (y - v);
    if (!std::isfinite(z) || d2 >= best_d2) return;
    best_d2 = d2;
    best = Eigen::Vector3f(static_cast<float>((x - camera.cx) * z / camera.fx),
                           static_cast<float>((y - camera.cy) * z / camera.fy), z);
  };
  // Square rings outward from (u, v), each's perimeter row by row; the first ring with a reading ends it.
  for (long r = 0; r <= reach && !best; ++r) {
    for (long y = std::max(0L, v - r); y <= std::min<long>(depth.height - 1, v + r); ++y) {
      if (std::abs(y - v) == r) {
        for (long x = u - r; x <= u + r; ++x) consider(x, y);
      } else {
        consider(u - r, y);
        consider(u + r, y);
      }
    }
  }
  return best;
}

}  // namespace weft::engine
