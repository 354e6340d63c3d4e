// Drawing the pick-up selection (see pickup_overlay.hpp) with OpenCV.
#include "weft/harness/common/pickup_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

// Heights from 0 (black) to the 99th-percentile height (white); holes dark blue.
cv::Mat height_background(const Image<float>& height) {
  std::vector<float> values;
  for (int y = 0; y < height.height(); ++y) {
    for (int x = 0; x < height.width(); ++x) {
      if (std::isfinite(height.at(x, y))) values.push_back(height.at(x, y));
    }
  }
  float top = 0.05f;
  if (!values.empty()) {
    const std::size_t k = values.size() * 99 / 100;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    top = std::max(1e-3f, values[k]);
  }
  cv::Mat bgr(height.height(), height.width(), CV_8UC3);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const float h = height.at(x, y);
      const auto g = static_cast<std::uint8_t>(std::clamp(h / top, 0.0f, 1.0f) * 220.0f);
      bgr.at<cv::Vec3b>(y, x) = std::isfinite(h) ? cv::Vec3b(g, g, g) : cv::Vec3b(80, 20, 20);
    }
  }
  return bgr;
}

void draw_segment_borders(cv::Mat& bgr, const engine::Segmentation& s) {
  for (int y = 0; y + 1 < bgr.rows; ++y) {
    for (int x = 0; x + 1 < bgr.cols; ++x) {
      const std::int32_t l = s.labels.at(x, y);
      if (l != s.labels.at(x + 1, y) || l != s.labels.at(x, y + 1)) bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(255, 160, 0);
    }
  }
}

void draw_gripper(cv::Mat& bgr, const ridge::RidgePoint& p, float half_opening_px, float half_width_px,
                  const cv::Scalar& colour) {
  const float nx = p.normal_x, ny = p.normal_y;
  for (int side : {-1, 1}) {
    const cv::Point2f jaw(p.x + side * half_opening_px * nx, p.y + side * half_opening_px * ny);
    const cv::Point2f along(-ny * half_width_px, nx * half_width_px);
    cv::line(bgr, jaw - along, jaw + along, colour, 2, cv::LINE_AA);
  }
}

}  // namespace

void write_pickup_overlay(const std::string& path, const engine::PileGraspSelection& selection,
                          const engine::JawGripper& gripper, float metres_per_pixel) {
  cv::Mat bgr = height_background(selection.height);
  draw_segment_borders(bgr, selection.segments);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      if (selection.ridges.at(x, y) != 0) bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(0, 0, 200);
    }
  }
  for (const ridge::RidgePoint& p : selection.points) cv::circle(bgr, {p.x, p.y}, 2, cv::Scalar(0, 220, 255), -1);
  const float half_opening = 0.5f * gripper.opening_m / metres_per_pixel;
  const float half_width = 0.5f * gripper.jaw_width_m / metres_per_pixel;
  const int shown = std::min<int>(5, static_cast<int>(selection.grasps.size()));
  for (int rank = shown - 1; rank >= 0; --rank) {
    const ridge::RidgePoint& p = selection.grasps[rank].candidate.point;
    const cv::Scalar colour = rank == 0 ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 0, 255);
    draw_gripper(bgr, p, half_opening, half_width, colour);
    cv::putText(bgr, std::to_string(rank + 1), {p.x + 6, p.y - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1,
                cv::LINE_AA);
  }
  bool written = false;
  try {
    written = cv::imwrite(path, bgr);
  } catch (const cv::Exception&) {
    written = false;
  }
  require(written, ErrorCode::bad_file, "cannot write the pick-up overlay to " + path);
}

}  // namespace weft::harness
