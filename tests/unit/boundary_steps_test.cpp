// The steps between the contour graph and the boundary polygon (seed 004 §IV-C) on inputs whose answer is
// known: staircase corners, edge pinholes, the convexity criterion (Fig. 5), corners of a square, lifting.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/engine/boundary/boundary_criteria.hpp"
#include "weft/engine/boundary/contour_polygon.hpp"
#include "weft/engine/boundary/edge_cleanup.hpp"
#include "weft/engine/boundary/skeleton_cleanup.hpp"

namespace weft {
namespace {

int count(const Image<std::uint8_t>& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) != 0 ? 1 : 0;
  return n;
}

TEST(SkeletonCleanup, StaircaseLosesItsCornersAndNoJunctionRemains) {
  // A 4-connected staircase: (0,0) (1,0) (1,1) (2,1) (2,2) ... every step corner has three neighbours.
  Image<std::uint8_t> s(20, 20);
  for (int i = 0; i < 9; ++i) s.at(i + 1, i + 1) = s.at(i + 2, i + 1) = 255;
  EXPECT_GT(contour::build_contour_graph(s.view()).nodes.size(), 0u);
  const int deleted = contour::remove_staircase_corners(s.view());
  EXPECT_GT(deleted, 0);
  EXPECT_EQ(contour::build_contour_graph(s.view()).nodes.size(), 0u);  // one clean 8-connected line
  EXPECT_EQ(count(s), 18 - deleted);
}

TEST(SkeletonCleanup, KeepsARingAndAPlusJunction) {
  Image<std::uint8_t> ring(12, 12);
  for (int i = 3; i <= 8; ++i) ring.at(i, 2) = ring.at(i, 9) = ring.at(2, i) = ring.at(9, i) = 255;
  EXPECT_EQ(contour::remove_staircase_corners(ring.view()), 0);  // diagonal corners are not 4-connected steps
  Image<std::uint8_t> plus(11, 11);
  for (int i = 1; i < 10; ++i) plus.at(5, i) = plus.at(i, 5) = 255;
  EXPECT_EQ(contour::remove_staircase_corners(plus.view()), 0);
}

TEST(EdgeCleanup, FillsPinholesButNotLargeHolesOrTheOutside) {
  Image<std::uint8_t> e(30, 30);
  for (int y = 2; y < 28; ++y)
    for (int x = 2; x < 28; ++x) e.at(x, y) = 255;
  e.at(5, 5) = 0;  // a pinhole
  for (int y = 10; y < 20; ++y)
    for (int x = 10; x < 20; ++x) e.at(x, y) = 0;  // a 100 px hole
  EXPECT_EQ(contour::fill_small_holes(e.view(), 40), 1);
  EXPECT_EQ(e.at(5, 5), 255);
  EXPECT_EQ(e.at(15, 15), 0);
  EXPECT_EQ(e.at(0, 0), 0);
  EXPECT_THROW(contour::fill_small_holes(e.view(), -1), Error);
}

TEST(Convexity, ARidgeSticksOutAndAStepDoesNotOnItsNearSide) {
  // A ridge along x = 20 (nearer than both sides) and, for the same line, a slope falling away to one side
  // only: the ridge's points fulfil the criterion, the slope's do not.
  Image<float> ridge(40, 40), slope(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      ridge.at(x, y) = 1.0f + 0.01f * static_cast<float>(std::abs(x - 20));
      slope.at(x, y) = 1.0f - 0.01f * static_cast<float>(x - 20);
    }
  std::vector<contour::Pixel> line;
  for (int y = 5; y < 35; ++y) line.push_back({20, y});
  const contour::ConvexityParams params;
  for (bool c : contour::convex_points(ridge.view(), line, params)) EXPECT_TRUE(c);
  for (bool c : contour::convex_points(slope.view(), line, params)) EXPECT_FALSE(c);
  // Against no reading at all on one side (a silhouette in front of nothing) the ridge is still convex.
  for (int y = 0; y < 40; ++y)
    for (int x = 24; x < 40; ++x) ridge.at(x, y) = std::numeric_limits<float>::quiet_NaN();
  for (bool c : contour::convex_points(ridge.view(), line, params)) EXPECT_TRUE(c);
}

TEST(PolygonCorners, SquareContourHasItsFourCorners) {
  std::vector<contour::Pixel> square;
  for (int i = 0; i < 20; ++i) square.push_back({10 + i, 10});
  for (int i = 0; i < 20; ++i) square.push_back({30, 10 + i});
  for (int i = 0; i < 20; ++i) square.push_back({30 - i, 30});
  for (int i = 0; i < 20; ++i) square.push_back({10, 30 - i});
  const std::vector<int> corners = contour::polygon_corners(square, {});
  ASSERT_EQ(corners.size(), 4u);
  for (int c : corners) {
    const contour::Pixel p = square[static_cast<std::size_t>(c)];
    EXPECT_TRUE((p.x == 10 || p.x == 30) && (p.y == 10 || p.y == 30)) << p.x << "," << p.y;
  }
}

TEST(PolygonCorners, SmoothCircleGetsAPolygonWithinTheDeviation) {
  std::vector<contour::Pixel> circle;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * std::numbers::pi * i / 200;
    circle.push_back(
        {static_cast<int>(std::lround(50 + 30 * std::cos(a))), static_cast<int>(std::lround(50 + 30 * std::sin(a)))});
  }
  const std::vector<int> corners = contour::polygon_corners(circle, {});
  EXPECT_GE(corners.size(), 8u);  // 2 px from a radius-30 circle needs sides of at most ~22 px
  EXPECT_LE(corners.size(), 40u);
}

TEST(Lifting, CornerGoesToTheNearestReadingAlongItsRay) {
  CameraIntrinsics camera;
  camera.width = 40;
  camera.height = 30;
  camera.cx = 20;
  camera.cy = 15;
  camera.fx = camera.fy = 100;
  Image<float> depth(40, 30, 1, 2.0f);
  depth.at(31, 15) = 1.0f;  // one nearer reading next to the corner pixel (30, 15)
  const std::vector<Eigen::Vector3d> p = contour::lift_to_3d(depth.view(), camera, {{30, 15}, {5, 5}}, 2);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].z(), 1.0);
  EXPECT_DOUBLE_EQ(p[0].x(), 0.1);  // (30 − 20) / 100 · 1 m: the ray of (30, 15), not of (31, 15)
  EXPECT_DOUBLE_EQ(p[1].z(), 2.0);
}

TEST(Roi, SphereAroundAPointProjectsToAClippedBox) {
  CameraIntrinsics camera;  // 640×480, f = 525
  const boundary::Roi roi = boundary::roi_around({0, 0, 1.0}, 0.1, camera);
  EXPECT_NEAR(roi.x0, 320 - 52.5, 1.5);
  EXPECT_NEAR(roi.x1, 320 + 52.5, 1.5);
  const boundary::Roi clipped = boundary::roi_around({1.0, 0, 1.0}, 0.5, camera);
  EXPECT_EQ(clipped.x1, 640);
  EXPECT_THROW(boundary::roi_around({0, 0, -1.0}, 0.1, camera), Error);
}

}  // namespace
}  // namespace weft
