// Contour extraction of the laid garment (table_contour.hpp).
#include "weft/engine/spreading/table_contour.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "weft/core/error.hpp"

namespace weft::engine {

std::vector<Eigen::Vector2i> outer_border(ConstImageView<std::uint8_t> mask) {
  cv::Mat binary(mask.height, mask.width, CV_8UC1);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) binary.at<std::uint8_t>(y, x) = mask.at(x, y) != 0 ? 255 : 0;
  }
  std::vector<std::vector<cv::Point>> borders;
  cv::findContours(binary, borders, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const std::vector<cv::Point>* largest = nullptr;
  double largest_area = 0;
  for (const auto& border : borders) {
    const double area = cv::contourArea(border);
    if (border.size() >= 3 && area > largest_area) largest_area = area, largest = &border;
  }
  std::vector<Eigen::Vector2i> out;
  if (largest == nullptr) return out;
  for (const cv::Point& p : *largest) out.emplace_back(p.x, p.y);
  return out;
}

Contour2 resample_closed(const Contour2& polyline, int points) {
  require(polyline.size() >= 3 && points >= 3, ErrorCode::invalid_argument,
          "resample_closed: needs a closed contour of at least 3 points and at least 3 samples");
  const std::size_t n = polyline.size();
  std::vector<double> along(n + 1, 0.0);  // arc length at each vertex, the first one again at the end
  for (std::size_t i = 0; i < n; ++i) along[i + 1] = along[i] + (polyline[(i + 1) % n] - polyline[i]).norm();
  const double length = along[n];
  require(std::isfinite(length) && length > 0, ErrorCode::invalid_argument,
          "resample_closed: the contour has no length");
  Contour2 out;
  out.reserve(static_cast<std::size_t>(points));
  std::size_t edge = 0;
  for (int k = 0; k < points; ++k) {
    const double s = length * k / points;
    while (edge + 1 < n && along[edge + 1] <= s) ++edge;
    const double span = along[edge + 1] - along[edge];
    const double t = span > 0 ? (s - along[edge]) / span : 0.0;
    out.push_back((1 - t) * polyline[edge] + t * polyline[(edge + 1) % n]);
  }
  return out;
}

Contour2 counter_clockwise(Contour2 contour) {
  double twice_area = 0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Eigen::Vector2d& a = contour[i];
    const Eigen::Vector2d& b = contour[(i + 1) % contour.size()];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (twice_area < 0 && contour.size() > 1) std::reverse(contour.begin() + 1, contour.end());
  return contour;
}

Contour2 table_contour(const DepthFrame& frame, const TablePlane& table, const Eigen::Isometry3d& camera_to_world,
                       const TableContourParams& params) {
  require(params.points >= 3 && params.min_height_m >= 0, ErrorCode::invalid_argument,
          "table_contour: needs at least 3 points and a height threshold ≥ 0");
  const OrganizedCloud cloud = to_cloud(frame);
  const Image<float> height = height_map(cloud, table);
  Image<std::uint8_t> mask(cloud.width(), cloud.height(), 1);
  for (int y = 0; y < cloud.height(); ++y) {
    for (int x = 0; x < cloud.width(); ++x) {
      const bool cloth = height.at(x, y) > params.min_height_m;
      const auto inside = [&] {
        const Eigen::Vector3d p =
            camera_to_world * Eigen::Vector3d(cloud.x.at(x, y), cloud.y.at(x, y), cloud.z.at(x, y));
        return params.area->contains(p.head<2>());
      };
      mask.at(x, y) = cloth && (!params.area || inside()) ? 1 : 0;
    }
  }
  return mask_contour(mask.view(), cloud, camera_to_world, params.points);
}

Contour2 mask_contour(ConstImageView<std::uint8_t> mask, const OrganizedCloud& cloud,
                      const Eigen::Isometry3d& camera_to_world, int points) {
  require(mask.width == cloud.width() && mask.height == cloud.height(), ErrorCode::size_mismatch,
          "mask_contour: the mask and the cloud differ in size");
  Contour2 world;
  for (const Eigen::Vector2i& p : outer_border(mask)) {
    const Eigen::Vector3d camera(cloud.x.at(p.x(), p.y()), cloud.y.at(p.x(), p.y()), cloud.z.at(p.x(), p.y()));
    if (camera.allFinite()) world.push_back((camera_to_world * camera).head<2>());
  }
  if (world.size() < 3) return {};
  // The turn of the traced border depends on how the camera looks at the table: set it in world terms.
  return counter_clockwise(resample_closed(world, points));
}

}  // namespace weft::engine
