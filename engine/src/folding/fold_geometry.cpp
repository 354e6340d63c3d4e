// Fold-line geometry (fold_geometry.hpp); the union of the mirrored flap and the part that stays is
// rasterized with OpenCV and traced back, simpler and as exact as the cell size for the prediction.
#include "weft/engine/folding/fold_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "weft/core/error.hpp"
#include "weft/engine/folding/polygon_model.hpp"

namespace weft::folding {
namespace {

double side(const FoldLine& line, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = line.direction.normalized(), r = p - line.point;
  return d.x() * r.y() - d.y() * r.x();
}

// Sutherland–Hodgman clipping of `polygon` to the half-plane where side() has the sign of `keep`.
std::vector<Eigen::Vector2d> clip(const std::vector<Eigen::Vector2d>& polygon, const FoldLine& line, double keep) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double sa = keep * side(line, a), sb = keep * side(line, b);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) out.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return out;
}

}  // namespace

bool on_flap_side(const FoldLine& line, const Eigen::Vector2d& p) {
  const double flap = side(line, line.flap);
  return flap != 0 && side(line, p) * flap > 0;
}

Eigen::Vector2d mirror(const FoldLine& line, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = line.direction.normalized();
  const Eigen::Vector2d foot = line.point + (p - line.point).dot(d) * d;
  return 2 * foot - p;
}

std::vector<Eigen::Vector2d> fold_polygon(const std::vector<Eigen::Vector2d>& polygon, const FoldLine& line,
                                          double cell_m, double tolerance_m) {
  require(polygon.size() >= 3, ErrorCode::invalid_argument, "fold polygon: needs at least 3 points");
  require(line.direction.allFinite() && line.direction.norm() > 1e-9 && line.point.allFinite() && cell_m > 0,
          ErrorCode::invalid_argument, "fold polygon: needs a fold line with a direction and a positive cell size");
  const double flap_sign = side(line, line.flap) >= 0 ? 1.0 : -1.0;
  const std::vector<Eigen::Vector2d> stays = clip(polygon, line, -flap_sign);
  std::vector<Eigen::Vector2d> flap = clip(polygon, line, flap_sign);
  for (auto& p : flap) p = mirror(line, p);
  if (stays.size() < 3) return {};
  Eigen::Vector2d lo = stays[0], hi = stays[0];
  for (const std::vector<Eigen::Vector2d>* part : {&stays, static_cast<const std::vector<Eigen::Vector2d>*>(&flap)}) {
    for (const auto& p : *part) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  lo.array() -= 4 * cell_m, hi.array() += 4 * cell_m;
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m)) + 1,
            h = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m)) + 1;
  require(static_cast<double>(w) * h < 4e7, ErrorCode::invalid_argument,
          "fold polygon: the polygon is too large for the cell size");
  cv::Mat raster = cv::Mat::zeros(h, w, CV_8U);
  const auto to_cells = [&](const std::vector<Eigen::Vector2d>& part) {
    std::vector<cv::Point> cells;
    for (const auto& p : part)
      cells.emplace_back(static_cast<int>(std::lround((p.x() - lo.x()) / cell_m)),
                         static_cast<int>(std::lround((p.y() - lo.y()) / cell_m)));
    return cells;
  };
  std::vector<std::vector<cv::Point>> parts = {to_cells(stays)};
  if (flap.size() >= 3) parts.push_back(to_cells(flap));
  for (const auto& part : parts) cv::fillPoly(raster, std::vector<std::vector<cv::Point>>{part}, 255);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(raster, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  std::vector<cv::Point> simple;
  cv::approxPolyDP(*largest, simple, tolerance_m / cell_m, true);
  std::vector<Eigen::Vector2d> out;
  for (const auto& c : simple) out.emplace_back(lo.x() + c.x * cell_m, lo.y() + c.y * cell_m);
  if (signed_area(out) < 0) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Eigen::Vector2d> fold_grasps(const std::vector<Eigen::Vector2d>& polygon, const FoldLine& line,
                                         double min_reach_m) {
  const Eigen::Vector2d d = line.direction.normalized();
  std::vector<Eigen::Vector2d> flap;
  for (const auto& p : polygon) {
    if (on_flap_side(line, p)) flap.push_back(p);
  }
  if (flap.empty()) return {};
  const auto distance = [&](const Eigen::Vector2d& p) { return std::abs(side(line, p)); };
  const Eigen::Vector2d first = *std::max_element(
      flap.begin(), flap.end(), [&](const auto& a, const auto& b) { return distance(a) < distance(b); });
  const auto along = [&](const Eigen::Vector2d& p) { return std::abs((p - first).dot(d)); };
  std::vector<Eigen::Vector2d> grasps = {first};
  double span = 0;
  Eigen::Vector2d second = first;
  for (const auto& p : flap) {
    if (distance(p) >= min_reach_m && along(p) * distance(p) > span) span = along(p) * distance(p), second = p;
  }
  if (along(second) > 0.05) grasps.push_back(second);  // a second grasp only where it holds another part of the edge
  return grasps;
}

Eigen::Isometry2d rigid_alignment(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
  require(from.size() == to.size() && from.size() >= 2, ErrorCode::invalid_argument,
          "rigid alignment: needs at least 2 corresponding pairs");
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) a += from[i], b += to[i];
  a /= static_cast<double>(from.size()), b /= static_cast<double>(to.size());
  double dot = 0, cross = 0;  // the best angle in closed form: atan2(Σ p × q, Σ p · q) over the centred pairs
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector2d p = from[i] - a, q = to[i] - b;
    dot += p.dot(q), cross += p.x() * q.y() - p.y() * q.x();
  }
  const Eigen::Rotation2Dd turn(std::atan2(cross, dot));
  Eigen::Isometry2d motion = Eigen::Isometry2d::Identity();
  motion.linear() = turn.toRotationMatrix();
  motion.translation() = b - turn * a;
  return motion;
}

FoldLine transformed(const FoldLine& line, const Eigen::Isometry2d& motion) {
  return {motion * line.point, motion.linear() * line.direction, motion * line.flap};
}

}  // namespace weft::folding
