// Boundary grasp of seed 004 §IV-D: segment energies (eqs. 1–4), the shoelace direction (eq. 5), a RANSAC
// plane and the regrasp pose.
#include "weft/engine/boundary/boundary_grasp.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"

namespace weft::boundary {
namespace {

// The point at arc length s along the closed polyline (s taken modulo its length).
Eigen::Vector3d at_arc_length(const std::vector<Eigen::Vector3d>& b, const std::vector<double>& cumulative, double s) {
  const double total = cumulative.back();
  s = std::fmod(s, total);
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin())) - 1;
  const Eigen::Vector3d& a = b[i % b.size()];
  const Eigen::Vector3d& c = b[(i + 1) % b.size()];
  const double span = cumulative[i + 1] - cumulative[i];
  return span > 0 ? a + (c - a) * ((s - cumulative[i]) / span) : a;
}

// Eqs. (2)–(4) for one segment.
double energy(const std::vector<Eigen::Vector3d>& p, const std::optional<Segment>& previous, int direction,
              const GraspParams& params) {
  const Eigen::Vector3d chord = p.front() - p.back();
  const double chord_length = std::max(chord.norm(), 1e-9);
  const double curvature = params.segment_length_m / chord_length;
  double distance = 0;
  if (previous && previous->points.size() == p.size()) {
    for (std::size_t i = 0; i < p.size(); ++i) distance += (p[i] - previous->points[i]).norm();
    distance /= static_cast<double>(p.size()) * params.segment_length_m;
  }
  const Eigen::Vector3d v_des(0, 0, params.left_hand ? 1.0 : -1.0);
  const double reachability = -(direction * chord / chord_length).dot(v_des);
  return params.alpha * curvature + params.beta * distance + params.gamma * reachability;
}

// Limits v's angle to the plane z = 0 to max_deg (§IV-D: a relaxed elbow). A steeper v keeps the sign of its
// elevation but takes the heading of `into_opening`: the heading of a near-vertical plane normal is only the
// plane's slight tilt, noise for an opening that faces up or down, while the hand has to come from the side
// the opening is seen from.
Eigen::Vector3d limit_elevation(const Eigen::Vector3d& v, const Eigen::Vector3d& into_opening, double max_deg) {
  const Eigen::Vector3d flat(v.x(), v.y(), 0);
  const double elevation = std::atan2(v.z(), flat.norm());
  const double max_rad = max_deg * std::numbers::pi / 180;
  if (std::abs(elevation) <= max_rad) return v.normalized();
  const Eigen::Vector3d seen(into_opening.x(), into_opening.y(), 0);
  const Eigen::Vector3d heading = seen.norm() > 0 ? seen.normalized() : flat.normalized();
  if (!heading.allFinite()) return v.normalized();  // vertical on both counts: no heading to keep
  const double e = std::copysign(max_rad, elevation);
  return (heading * std::cos(e) + Eigen::Vector3d::UnitZ() * std::sin(e)).normalized();
}

}  // namespace

int rotation_direction(const std::vector<Eigen::Vector3d>& b) {
  double twice_area = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Eigen::Vector3d& p = b[i];
    const Eigen::Vector3d& q = b[(i + 1) % b.size()];
    twice_area += p.x() * q.z() - q.x() * p.z();
  }
  return (twice_area > 0) - (twice_area < 0);
}

std::optional<Segment> best_segment(const std::vector<Eigen::Vector3d>& boundary,
                                    const std::optional<Segment>& previous, const GraspParams& params) {
  require(params.segment_length_m > 0 && params.segment_points >= 2, ErrorCode::invalid_argument,
          "boundary segments of " + std::to_string(params.segment_length_m) + " m and " +
              std::to_string(params.segment_points) + " points");
  if (boundary.size() < 3) return std::nullopt;
  std::vector<double> cumulative{0};
  for (std::size_t i = 0; i < boundary.size(); ++i)
    cumulative.push_back(cumulative.back() + (boundary[(i + 1) % boundary.size()] - boundary[i]).norm());
  if (cumulative.back() < 2 * params.segment_length_m) return std::nullopt;
  const int direction = rotation_direction(boundary);
  // Start points every N-th of a segment along the boundary: every segment of length L, to that resolution.
  const double step = params.segment_length_m / (params.segment_points - 1);
  std::optional<Segment> best;
  for (double start = 0; start < cumulative.back(); start += step) {
    Segment s;
    for (int i = 0; i < params.segment_points; ++i)
      s.points.push_back(at_arc_length(boundary, cumulative, start + i * step));
    s.energy = energy(s.points, previous, direction, params);
    if (!best || s.energy < best->energy) best = std::move(s);
  }
  return best;
}

std::vector<std::size_t> ransac_plane_inliers(const std::vector<Eigen::Vector3d>& points, const GraspParams& params) {
  require(points.size() >= 3, ErrorCode::invalid_argument,
          "a plane through " + std::to_string(points.size()) + " points (needs 3)");
  std::mt19937_64 random(params.seed);
  std::vector<std::size_t> best_inliers;
  for (int it = 0; it < params.ransac_iterations; ++it) {
    const Eigen::Vector3d& a = points[random() % points.size()];
    const Eigen::Vector3d& b = points[random() % points.size()];
    const Eigen::Vector3d& c = points[random() % points.size()];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    const Eigen::Vector3d u = n.normalized();
    std::vector<std::size_t> inliers;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::abs(u.dot(points[i] - a)) <= params.ransac_inlier_m) inliers.push_back(i);
    if (inliers.size() > best_inliers.size()) best_inliers = std::move(inliers);
  }
  require(best_inliers.size() >= 3, ErrorCode::invalid_argument, "boundary points are collinear: no plane");
  return best_inliers;
}

Eigen::Vector3d ransac_plane_normal(const std::vector<Eigen::Vector3d>& points, const GraspParams& params) {
  const std::vector<std::size_t> inliers = ransac_plane_inliers(points, params);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : inliers) mean += points[i];
  mean /= static_cast<double>(inliers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i : inliers) scatter += (points[i] - mean) * (points[i] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  return solver.eigenvectors().col(0).normalized();  // least spread: the normal
}

std::optional<BoundaryGrasp> boundary_grasp(const std::vector<Eigen::Vector3d>& boundary,
                                            const std::optional<Segment>& previous, const Eigen::Vector3d& into_opening,
                                            const GraspParams& params) {
  if (boundary.size() < 3) return std::nullopt;
  // Segments run along the plane's inliers only: a corner lifted onto the garment's inside, seen through
  // the opening, would otherwise make a long straight (low E_curv) chord across the hole.
  std::vector<Eigen::Vector3d> rim;
  for (std::size_t i : ransac_plane_inliers(boundary, params)) rim.push_back(boundary[i]);
  std::optional<Segment> segment = best_segment(rim, previous, params);
  if (!segment) return std::nullopt;
  BoundaryGrasp g;
  g.segment = std::move(*segment);
  g.plane_normal = ransac_plane_normal(boundary, params);
  const Eigen::Vector3d normal = g.plane_normal.dot(into_opening) < 0 ? -g.plane_normal : g.plane_normal;
  g.approach = limit_elevation(normal, into_opening, params.max_elevation_deg);
  const Eigen::Vector3d first = g.segment.points.front(), last = g.segment.points.back();
  const Eigen::Vector3d along = (first - last) - g.plane_normal * g.plane_normal.dot(first - last);
  g.orientation = (along - g.approach * g.approach.dot(along)).normalized();
  g.position = 0.5 * (first + last) + params.reach_m * g.approach;
  return g;
}

std::optional<BoundaryGrasp> boundary_grasp_seen(const std::vector<Eigen::Vector3d>& boundary_camera,
                                                 const Eigen::Isometry3d& camera_to_robot,
                                                 const std::optional<Segment>& previous, const GraspParams& params) {
  std::vector<Eigen::Vector3d> boundary;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : boundary_camera) boundary.push_back(camera_to_robot * p), centre += boundary.back();
  if (boundary.empty()) return std::nullopt;
  centre /= static_cast<double>(boundary.size());
  return boundary_grasp(boundary, previous, centre - camera_to_robot.translation(), params);
}

}  // namespace weft::boundary
