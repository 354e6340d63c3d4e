// Boundary grasp (seed 004 §IV-D) on rims whose answer is known: a circular opening in a tilted plane.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include <cmath>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/boundary_grasp.hpp"

namespace weft {
namespace {

// A circle of radius r around `centre` in the plane spanned by u and v, counter-clockwise from u to v.
std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                    double r, int n) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    points.push_back(centre + r * (std::cos(a) * u + std::sin(a) * v));
  }
  return points;
}

TEST(BoundaryGrasp, ShoelaceDirectionFlipsWithTheOrder) {
  std::vector<Eigen::Vector3d> rim = circle({0.5, 0, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.09, 60);
  EXPECT_EQ(boundary::rotation_direction(rim), 1);
  std::reverse(rim.begin(), rim.end());
  EXPECT_EQ(boundary::rotation_direction(rim), -1);
}

TEST(BoundaryGrasp, ReachabilityPicksTheSegmentRunningAlongTheHand) {
  // An opening facing the robot (normal −y), a circle in the x–z plane. E_curv is the same for every segment
  // of a circle, so E_dir decides: the left hand (v_des = +z) wants a·(p1 − pN) along +z.
  const auto rim = circle({0.5, 0.4, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.09, 120);
  boundary::GraspParams params;
  const std::optional<boundary::Segment> s = boundary::best_segment(rim, std::nullopt, params);
  ASSERT_TRUE(s.has_value());
  const Eigen::Vector3d chord = (s->points.front() - s->points.back()).normalized();
  EXPECT_GT(boundary::rotation_direction(rim) * chord.z(), 0.99);
  double length = 0;
  for (std::size_t i = 1; i < s->points.size(); ++i) length += (s->points[i] - s->points[i - 1]).norm();
  EXPECT_NEAR(length, 0.05, 0.002);
  params.left_hand = false;
  const Eigen::Vector3d right = (boundary::best_segment(rim, std::nullopt, params)->points.front() -
                                 boundary::best_segment(rim, std::nullopt, params)->points.back())
                                    .normalized();
  EXPECT_LT(boundary::rotation_direction(rim) * right.z(), -0.99);
}

TEST(BoundaryGrasp, StabilityKeepsLastFramesSegmentWhenOthersTie) {
  boundary::GraspParams params;
  params.gamma = 0;  // every segment of a circle ties on curvature; only E_dist is left
  boundary::Segment previous;
  const auto rim = circle({0.5, 0.4, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.09, 120);  // flat
  const double a0 = 1.0;  // the previous segment started at this angle
  for (int i = 0; i < params.segment_points; ++i) {
    const double a = a0 + 0.05 / 0.09 * i / (params.segment_points - 1);
    previous.points.push_back(Eigen::Vector3d(0.5 + 0.09 * std::cos(a), 0.4 + 0.09 * std::sin(a), 1));
  }
  const std::optional<boundary::Segment> s = boundary::best_segment(rim, previous, params);
  ASSERT_TRUE(s.has_value());
  EXPECT_LT((s->points.front() - previous.points.front()).norm(), 0.01);
}

TEST(BoundaryGrasp, PoseFromRansacPlaneWithOutliers) {
  // A rim in a plane tilted 40° up from the table, facing +y (into the opening), with 20 % outliers.
  const double tilt = 40 * std::numbers::pi / 180;
  const Eigen::Vector3d normal(0, std::cos(tilt), std::sin(tilt));
  const Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = normal.cross(u).normalized();
  std::vector<Eigen::Vector3d> rim = circle({0.5, 0.4, 1}, u, v, 0.09, 100);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> off(-0.1, 0.1);
  std::vector<Eigen::Vector3d> noisy = rim;
  for (int i = 0; i < 20; ++i) noisy.push_back(Eigen::Vector3d(0.5 + off(random), 0.4 + off(random), 1 + off(random)));
  boundary::GraspParams params;
  EXPECT_GT(std::abs(boundary::ransac_plane_normal(noisy, params).dot(normal)), 0.999);
  const std::optional<boundary::BoundaryGrasp> g = boundary::boundary_grasp(rim, std::nullopt, {0, 1, 0}, params);
  ASSERT_TRUE(g.has_value());
  EXPECT_GT(g->approach.y(), 0);                                               // into the opening
  EXPECT_NEAR(std::asin(g->approach.z()) * 180 / std::numbers::pi, 20, 1e-6);  // 40° limited to 20°
  EXPECT_NEAR(g->orientation.dot(g->approach), 0, 1e-9);
  EXPECT_NEAR(g->orientation.norm(), 1, 1e-9);
  const Eigen::Vector3d mid = 0.5 * (g->segment.points.front() + g->segment.points.back());
  EXPECT_NEAR((g->position - mid).norm(), 0.07, 1e-9);
}

TEST(BoundaryGrasp, SegmentsAvoidPointsOffThePlane) {
  // A flat rim with one point lifted 5 cm (a corner lifted onto the inside of the garment): the straight
  // chords to it would win on E_curv; the segment runs along the plane's inliers instead.
  std::vector<Eigen::Vector3d> rim =
      circle({0.5, 0.4, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.09, 16);
  rim[5].z() += 0.05;
  const boundary::GraspParams params;
  const std::vector<std::size_t> inliers = boundary::ransac_plane_inliers(rim, params);
  EXPECT_EQ(inliers.size(), rim.size() - 1);
  EXPECT_EQ(std::count(inliers.begin(), inliers.end(), 5u), 0);
  const std::optional<boundary::BoundaryGrasp> g = boundary::boundary_grasp(rim, std::nullopt, {0, 1, 0.3}, params);
  ASSERT_TRUE(g.has_value());
  for (const Eigen::Vector3d& p : g->segment.points) EXPECT_NEAR(p.z(), 1, 1e-9);
}

TEST(BoundaryGrasp, HorizontalOpeningIsApproachedFromWhereItIsSeen) {
  // An opening facing down, tilted 3° toward −y, seen from −y below: the limited approach keeps the upward
  // elevation but heads along the line of sight (+y), not along the tilt.
  const double tilt = 3 * std::numbers::pi / 180;
  const Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v(0, std::cos(tilt), std::sin(tilt));
  const auto rim = circle({0, 0, 1}, u, v, 0.09, 100);
  const boundary::GraspParams params;
  const std::optional<boundary::BoundaryGrasp> g = boundary::boundary_grasp(rim, std::nullopt, {0, 0.75, 0.2}, params);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(std::asin(g->approach.z()) * 180 / std::numbers::pi, 20, 1e-6);
  EXPECT_NEAR(g->approach.x(), 0, 1e-9);
  EXPECT_GT(g->approach.y(), 0.9);
}

TEST(BoundaryGrasp, TooShortOrBadInput) {
  const auto tiny = circle({0, 0, 1}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), 0.01, 20);
  EXPECT_FALSE(boundary::best_segment(tiny, std::nullopt, {}).has_value());
  boundary::GraspParams bad;
  bad.segment_length_m = 0;
  EXPECT_THROW(boundary::best_segment(tiny, std::nullopt, bad), Error);
  EXPECT_THROW(boundary::ransac_plane_normal({{0, 0, 0}, {1, 0, 0}}, {}), Error);
}

}  // namespace
}  // namespace weft
