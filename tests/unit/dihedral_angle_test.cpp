// The bending hinge's angle and gradient (dihedral_angle.hpp): zero when flat, signed by which way the
// triangles fold, a gradient that central differences confirm, and an angle within 2e-5 rad of atan2's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "weft/hw_emul/dihedral_angle.hpp"

namespace weft::hw_emul {
namespace {

using Eigen::Vector3f;

TEST(DihedralAngle, FlatIsZeroAndTheSignSaysWhichWayItFolds) {
  const Vector3f a(0, 0, 0), b(1, 0, 0), c(0.5f, 1, 0);
  EXPECT_NEAR(dihedral_angle(a, b, c, {0.5f, -1, 0}).angle, 0.0f, 1e-6f);
  // d lifted along the first triangle's normal (+z) by 45°: +π/4; pushed below it: −π/4.
  EXPECT_NEAR(dihedral_angle(a, b, c, {0.5f, -1, 1}).angle, std::numbers::pi_v<float> / 4, 2e-5f);
  EXPECT_NEAR(dihedral_angle(a, b, c, {0.5f, -1, -1}).angle, -std::numbers::pi_v<float> / 4, 2e-5f);
  // Folded almost flat onto the first triangle.
  EXPECT_NEAR(std::abs(dihedral_angle(a, b, c, {0.5f, 1, 1e-3f}).angle), std::numbers::pi_v<float>, 2e-3f);
}

TEST(DihedralAngle, ATriangleWithoutAreaHasNoAngle) {
  EXPECT_TRUE(dihedral_angle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0.5f, -1, 0}).degenerate);
  EXPECT_TRUE(dihedral_angle({0, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0.5f, -1, 0}).degenerate);
}

TEST(DihedralAngle, TheGradientMatchesCentralDifferences) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vector3f, 4> x;
    for (Vector3f& p : x) p = {u(random), u(random), u(random)};
    const DihedralAngle at = dihedral_angle(x[0], x[1], x[2], x[3]);
    if (at.degenerate || std::abs(at.angle) > 3.0f) continue;  // near ±π the difference would wrap
    for (int k = 0; k < 4; ++k) {
      for (int j = 0; j < 3; ++j) {
        constexpr float step = 1e-3f;
        std::array<Vector3f, 4> plus = x, minus = x;
        plus[k][j] += step;
        minus[k][j] -= step;
        const float difference = (dihedral_angle(plus[0], plus[1], plus[2], plus[3]).angle -
                                  dihedral_angle(minus[0], minus[1], minus[2], minus[3]).angle) /
                                 (2 * step);
        // Float central differences of a smooth function: 2 % of the largest component, plus 0.02 absolute.
        EXPECT_NEAR(at.gradient[k][j], difference, 0.02f + 0.02f * at.gradient[k].cwiseAbs().maxCoeff())
            << "trial " << trial << " vertex " << k << " axis " << j;
      }
    }
  }
}

TEST(DihedralAngle, TheAngleAgreesWithAtan2AllRoundTheTurn) {
  const Vector3f a(0, 0, 0), b(1, 0, 0), c(0.5f, 1, 0);
  for (int i = -179; i <= 179; ++i) {
    const double turn = i * std::numbers::pi / 180;
    // d on the unit circle about the edge, starting opposite c (flat) and turning towards +z.
    const Vector3f d(0.5f, static_cast<float>(-std::cos(turn)), static_cast<float>(std::sin(turn)));
    EXPECT_NEAR(dihedral_angle(a, b, c, d).angle, turn, 2e-5) << i << "°";
  }
}

}  // namespace
}  // namespace weft::hw_emul
