// Segmentation, contour and simplification on the table plane (garment_outline.hpp).
#include "weft/engine/folding/garment_outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "weft/core/error.hpp"
#include "weft/engine/folding/moore_contour.hpp"
#include "weft/engine/folding/polygon_model.hpp"

namespace weft::folding {

Eigen::Vector2d table_point(const TableCamera& camera, double u, double v) {
  const Eigen::Vector3d ray((u - camera.intrinsics.cx) / camera.intrinsics.fx,
                            (v - camera.intrinsics.cy) / camera.intrinsics.fy, 1);
  const engine::TablePlane& p = camera.plane;
  const double towards = p.nx * ray.x() + p.ny * ray.y() + p.nz * ray.z();
  const double t = -p.d / towards;
  if (!(t > 0) || !std::isfinite(t)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return (camera.pose * (t * ray)).head<2>();
}

Eigen::Vector2d table_pixel(const TableCamera& camera, const Eigen::Vector2d& point) {
  // The table plane in the world frame, n·x + d = 0, solved for the height at (x, y).
  const Eigen::Vector3d n = camera.pose.linear() * Eigen::Vector3d(camera.plane.nx, camera.plane.ny, camera.plane.nz);
  const double d = camera.plane.d - n.dot(camera.pose.translation());
  const double z = -(d + n.x() * point.x() + n.y() * point.y()) / n.z();
  const Eigen::Vector3d c = camera.pose.inverse() * Eigen::Vector3d(point.x(), point.y(), z);
  return {camera.intrinsics.fx * c.x() / c.z() + camera.intrinsics.cx,
          camera.intrinsics.fy * c.y() / c.z() + camera.intrinsics.cy};
}

Image<std::uint8_t> on_table(const engine::RgbdFrame& frame, const TableCamera& camera, const OutlineParams& params) {
  const OrganizedCloud cloud = engine::to_cloud(frame.depth);
  const Image<float> height = engine::height_map(cloud, camera.plane);
  Image<std::uint8_t> region(height.width(), height.height(), 1);
  for (int y = 0; y < height.height(); ++y) {
    for (int x = 0; x < height.width(); ++x) {
      const float h = height.at(x, y);
      const auto inside = [&] {
        const Eigen::Vector3d p = camera.pose * Eigen::Vector3d(cloud.x.at(x, y), cloud.y.at(x, y), cloud.z.at(x, y));
        return params.area->contains(p.head<2>());
      };
      region.at(x, y) = h >= params.min_height_m && h <= params.max_height_m && (!params.area || inside()) ? 255 : 0;
    }
  }
  return region;
}

TableBackground learn_table_background(const engine::RgbdFrame& empty, const Eigen::Isometry3d& camera_pose,
                                       const OutlineParams& params, int components) {
  TableBackground table;
  table.camera = {empty.depth.camera, camera_pose, engine::fit_table_plane(engine::to_cloud(empty.depth))};
  const Image<std::uint8_t> on = on_table(empty, table.camera, params);
  ColourMixtureParams mixture;
  mixture.components = components;
  table.colours = train_colour_mixture(empty.rgb.view(), on.view(), mixture);
  return table;
}

Image<std::uint8_t> garment_mask(const engine::RgbdFrame& frame, const ColourMixture& background,
                                 const TableCamera& camera, const OutlineParams& params) {
  require(frame.rgb.width() == frame.depth.depth.width() && frame.rgb.height() == frame.depth.depth.height(),
          ErrorCode::size_mismatch, "garment outline: colour and depth differ in size");
  const Image<std::uint8_t> region = on_table(frame, camera, params);
  return largest_region(segment_garment(frame.rgb.view(), region.view(), background, params.segmentation).view());
}

GarmentOutline garment_outline(const engine::RgbdFrame& frame, const ColourMixture& background,
                               const TableCamera& camera, const OutlineParams& params) {
  GarmentOutline out;
  out.mask = garment_mask(frame, background, camera, params);
  out.contour = moore_contour(out.mask.view());
  std::vector<Eigen::Vector2d> table;
  for (const contour::Pixel& p : out.contour) {
    const Eigen::Vector2d t = table_point(camera, p.x, p.y);
    if (t.allFinite()) table.push_back(t);
  }
  if (static_cast<int>(table.size()) < params.polyline.max_samples / 4 ||
      static_cast<int>(table.size()) < params.polyline.points)
    return out;
  for (int i : approximate_polygon(table, params.polyline)) out.polygon.push_back(table[static_cast<std::size_t>(i)]);
  if (signed_area(out.polygon) < 0) std::reverse(out.polygon.begin(), out.polygon.end());
  return out;
}

double overlap(ConstImageView<std::uint8_t> mask, const std::vector<Eigen::Vector2d>& polygon,
               const TableCamera& camera) {
  cv::Mat drawn = cv::Mat::zeros(mask.height, mask.width, CV_8U);
  std::vector<cv::Point> pixels;
  for (const auto& p : polygon) {
    const Eigen::Vector2d px = table_pixel(camera, p);
    pixels.emplace_back(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  }
  if (pixels.size() >= 3) cv::fillPoly(drawn, std::vector<std::vector<cv::Point>>{pixels}, 255);
  long both = 0, either = 0;
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const bool a = mask.at(x, y) != 0, b = drawn.at<std::uint8_t>(y, x) != 0;
      both += a && b;
      either += a || b;
    }
  }
  return either == 0 ? 0.0 : static_cast<double>(both) / static_cast<double>(either);
}

}  // namespace weft::folding
