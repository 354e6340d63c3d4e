// Pick-up grasp (seed 004 §V-B.2, eq. 6) on a synthetic cap lying on the table, fixed seeds: a dome over an
// elliptic footprint (half axes a along the cap, b across), table points and a smaller object beside it.
// Points spread evenly over an ellipse have λ_1 = a²/4, so eq. (6)'s line crosses the cap at a/4 from the
// centre toward the opening, and the dome is highest there on the cap's axis.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"
#include "weft/engine/boundary/pickup_grasp.hpp"

namespace weft {
namespace {
constexpr double a = 0.12, b = 0.07, height = 0.05;

struct TableScene {
  std::vector<Eigen::Vector3d> points;
  std::size_t cap_points = 0;
};

// The cap centred at `centre` with its axis (toward the opening) at `heading` radians, 2 mm sensor noise.
TableScene cap_on_table(const Eigen::Vector2d& centre, double heading, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::normal_distribution<double> noise(0, 0.002);
  TableScene s;
  const Eigen::Rotation2Dd turn(heading);
  while (s.points.size() < 3000) {
    const double u = unit(random), w = unit(random);
    if (u * u + w * w > 1) continue;
    const Eigen::Vector2d xy = centre + turn * Eigen::Vector2d(a * u, b * w);
    s.points.emplace_back(xy.x(), xy.y(), height * std::sqrt(1 - u * u - w * w) + 0.02 + noise(random));
  }
  s.cap_points = s.points.size();
  for (int i = 0; i < 4000; ++i)  // the table around it
    s.points.emplace_back(0.4 * unit(random), 0.4 * unit(random), noise(random));
  for (int i = 0; i < 300; ++i)  // a smaller object 25 cm away
    s.points.emplace_back(centre.x() + 0.25 + 0.02 * unit(random), centre.y() + 0.02 * unit(random),
                          0.03 + 0.01 * unit(random));
  return s;
}

TEST(PickupGrasp, GraspsTheDomeOnEquationSixsLine) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (double heading : {-std::numbers::pi / 2, 0.3, 2.0}) {
      const TableScene scene = cap_on_table({0.05, -0.02}, heading, seed);
      boundary::PickupParams params;
      params.opening_heading = Eigen::Vector2d(std::cos(heading), std::sin(heading));
      const boundary::PickupGrasp g = boundary::pickup_grasp(scene.points, params);
      EXPECT_EQ(g.cap_points, scene.cap_points) << "the table and the smaller object are not the cap";
      EXPECT_GT(g.v1.dot(params.opening_heading), 0.995);
      EXPECT_NEAR(std::sqrt(g.lambda1), a / 2, 0.003);
      EXPECT_NEAR(std::sqrt(g.lambda2), b / 2, 0.003);
      // Along the axis at a/4 from the centre (within the line's 1 cm band), on the axis, near the top.
      const Eigen::Vector2d offset = g.position.head<2>() - Eigen::Vector2d(0.05, -0.02);
      EXPECT_NEAR(offset.dot(params.opening_heading), a / 4, 0.011) << seed << " " << heading;
      EXPECT_NEAR(std::abs(offset.dot(Eigen::Vector2d(-params.opening_heading.y(), params.opening_heading.x()))), 0,
                  0.02);
      EXPECT_NEAR(g.position.z(), 0.02 + height * std::sqrt(1 - 1.0 / 16), 0.006);
      EXPECT_EQ(g.approach, Eigen::Vector3d(0, 0, -1));
      EXPECT_TRUE(g.orientation.isApprox(Eigen::Vector3d(-g.v1.x(), -g.v1.y(), 0)));
    }
  }
}

TEST(PickupGrasp, IsTheHighestPointNearTheLine) {
  const TableScene scene = cap_on_table({0, 0}, 0.7, 5);
  const boundary::PickupParams params;
  const boundary::PickupGrasp g = boundary::pickup_grasp(scene.points, params);
  const Eigen::Vector2d on_line = g.mean + 0.5 * std::sqrt(g.lambda1) * g.v1;
  EXPECT_LE(std::abs(g.v1.dot(g.position.head<2>() - on_line)), params.line_distance_m);
  for (std::size_t i = 0; i < scene.cap_points; ++i) {
    if (std::abs(g.v1.dot(scene.points[i].head<2>() - on_line)) <= params.line_distance_m) {
      EXPECT_LE(scene.points[i].z(), g.position.z());
    }
  }
}

TEST(PickupGrasp, SameSeedSameGraspAndTheOpeningChoiceFlipsIt) {
  const TableScene scene = cap_on_table({0, 0}, 0.7, 9);
  boundary::PickupParams params;
  const boundary::PickupGrasp g1 = boundary::pickup_grasp(scene.points, params);
  EXPECT_EQ(boundary::pickup_grasp(scene.points, params).position, g1.position);
  params.opening_heading = -params.opening_heading;
  const boundary::PickupGrasp g2 = boundary::pickup_grasp(scene.points, params);
  EXPECT_TRUE(g2.v1.isApprox(-g1.v1));
  EXPECT_GT((g2.position - g1.position).head<2>().dot(g2.v1), 2 * a / 4 - 0.03);  // the other end
}

TEST(PickupGrasp, BadInputThrows) {
  EXPECT_THROW(boundary::pickup_grasp({}, {}), Error);
  const std::vector<Eigen::Vector3d> table{{0, 0, 0}, {0.1, 0, 0.001}, {0, 0.1, -0.001}, {0.1, 0.1, 0}};
  EXPECT_THROW(boundary::pickup_grasp(table, {}), Error);
  boundary::PickupParams bad;
  bad.cluster_gap_m = 0;
  EXPECT_THROW(boundary::pickup_grasp(cap_on_table({0, 0}, 0, 1).points, bad), Error);
  bad = {};
  bad.opening_heading.setZero();
  EXPECT_THROW(boundary::pickup_grasp(cap_on_table({0, 0}, 0, 1).points, bad), Error);
}

}  // namespace
}  // namespace weft
