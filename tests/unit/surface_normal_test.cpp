// The seen sheet's normal around a regrasp target (surface_normal.hpp), fixed seeds: a noisy tilted plane,
// a line of points (no plane), too few points, and points beyond the radius, which must not count.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "weft/engine/perception/surface_normal.hpp"

namespace weft {
namespace {

// Points spread over a 10 cm square of the plane through the origin with unit normal `normal`, 2 mm noise
// along the normal (hw_emul's Kinect model is of that order at 1.3 m).
std::vector<Eigen::Vector3f> noisy_plane(const Eigen::Vector3f& normal, int count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<float> across(-0.05f, 0.05f);
  std::normal_distribution<float> noise(0, 0.002f);
  const Eigen::Vector3f u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < count; ++i) points.push_back(across(random) * u + across(random) * v + noise(random) * normal);
  return points;
}

TEST(SurfaceNormal, ANoisyTiltedSheetGivesItsNormal) {
  const Eigen::Vector3f normal = Eigen::Vector3f(0.3f, -0.8f, 0.5f).normalized();
  const auto found = engine::surface_normal_near(noisy_plane(normal, 400, 7), Eigen::Vector3f::Zero(), 0.04f);
  ASSERT_TRUE(found.has_value());
  // The sign is arbitrary; 2 mm of noise over a 4 cm patch tilts the fit by a few degrees at most (cos 5°).
  EXPECT_GT(std::abs(found->dot(normal)), 0.996f);
  EXPECT_NEAR(found->norm(), 1.0f, 1e-5f);
}

TEST(SurfaceNormal, PointsOnALineHaveNoNormal) {
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 50; ++i) line.push_back(Eigen::Vector3f(0.001f * static_cast<float>(i), 0, 0));
  EXPECT_FALSE(engine::surface_normal_near(line, Eigen::Vector3f::Zero(), 0.04f).has_value());
}

TEST(SurfaceNormal, TooFewPointsNearTheTargetHaveNoNormal) {
  const std::vector<Eigen::Vector3f> points = noisy_plane(Eigen::Vector3f::UnitZ(), 400, 3);
  // 400 points over 100 cm²: about 2 within 4 mm of the centre, fewer than the 6 a normal needs.
  EXPECT_FALSE(engine::surface_normal_near(points, Eigen::Vector3f::Zero(), 0.004f).has_value());
  EXPECT_FALSE(engine::surface_normal_near({}, Eigen::Vector3f::Zero(), 0.04f).has_value());
}

TEST(SurfaceNormal, OnlyThePointsWithinTheRadiusCount) {
  // A horizontal sheet at the target and a vertical wall 10 cm away: the wall must not tilt the normal.
  std::vector<Eigen::Vector3f> points = noisy_plane(Eigen::Vector3f::UnitZ(), 400, 11);
  for (const Eigen::Vector3f& p : noisy_plane(Eigen::Vector3f::UnitX(), 400, 12))
    points.push_back(p + Eigen::Vector3f(0.1f, 0, 0));
  const auto found = engine::surface_normal_near(points, Eigen::Vector3f::Zero(), 0.04f);
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(std::abs(found->z()), 0.996f);
}

}  // namespace
}  // namespace weft
