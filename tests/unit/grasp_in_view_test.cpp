// ARF's grasp point between the camera frame and the view: a point comes back from its box place and depth
// behind the seen surface, and a place without a reading takes the nearest one.
#include "weft/engine/recognition/grasp_in_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "weft/core/image.hpp"

namespace weft::engine {
namespace {

const CameraIntrinsics camera{262.5, 262.5, 159.5, 119.5, 320, 240};

// A wall 1.2 m away seen in the box (100, 40)–(199, 199); NaN elsewhere.
Image<float> wall() {
  Image<float> depth(320, 240, 2, std::numeric_limits<float>::quiet_NaN());
  for (int y = 40; y < 200; ++y)
    for (int x = 100; x < 200; ++x) depth.at(x, y) = 1.2f;
  return depth;
}

Eigen::Vector3f pixel_point(int x, int y, float z) {
  return {static_cast<float>((x - camera.cx) * z / camera.fx), static_cast<float>((y - camera.cy) * z / camera.fy), z};
}

TEST(GraspInView, APointSeenInTheViewComesBackFromItsPlaceInTheBox) {
  const Image<float> depth = wall();
  const arf::ViewInput view{depth.view(), {100, 40, 100, 160}};
  const Eigen::Vector3f point = pixel_point(150, 60, 1.2f);
  const Eigen::Vector3f in_view = grasp_in_view(point, view, camera);
  EXPECT_NEAR(in_view.x(), 0.5f, 1e-4f);
  EXPECT_NEAR(in_view.y(), 0.125f, 1e-4f);
  EXPECT_NEAR(in_view.z(), 0.0f, 1e-6f);  // on the seen surface
  const auto back = point_in_view(in_view, view, camera);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - point).norm(), 1e-5f);
}

TEST(GraspInView, AHiddenPointKeepsItsDepthBehindTheSeenSurface) {
  const Image<float> depth = wall();
  const arf::ViewInput view{depth.view(), {100, 40, 100, 160}};
  const Eigen::Vector3f behind = pixel_point(120, 100, 1.3f);  // 10 cm behind the wall
  const Eigen::Vector3f in_view = grasp_in_view(behind, view, camera);
  EXPECT_NEAR(in_view.z(), 0.1f, 1e-5f);
  const auto seen = seen_point_at(in_view.head<2>(), view, camera);
  ASSERT_TRUE(seen.has_value());
  EXPECT_LT((*seen - pixel_point(120, 100, 1.2f)).norm(), 1e-5f);
  const auto back = point_in_view(in_view, view, camera);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT((*back - behind).norm(), 1e-5f);
}

TEST(GraspInView, APlaceWithoutAReadingTakesTheNearestWithinAQuarterOfTheBox) {
  const Image<float> depth = wall();
  const arf::GarmentBox box{100, 40, 100, 160};
  // 10 px left of the wall's left edge: the nearest reading is on that edge, same row.
  const auto near = seen_point_at({-0.1f, 0.5f}, {depth.view(), box}, camera);
  ASSERT_TRUE(near.has_value());
  EXPECT_LT((*near - pixel_point(100, 120, 1.2f)).norm(), 1e-5f);
  // 50 px left (a quarter of the box's 160 px side is 40 px): nothing.
  EXPECT_FALSE(seen_point_at({-0.5f, 0.5f}, {depth.view(), box}, camera).has_value());
  EXPECT_FALSE(seen_point_at({NAN, 0.5f}, {depth.view(), box}, camera).has_value());
  EXPECT_FALSE(point_in_view({-0.5f, 0.5f, 0.0f}, {depth.view(), box}, camera).has_value());
}

}  // namespace
}  // namespace weft::engine
