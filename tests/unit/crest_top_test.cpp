// Crest refinement on a broad top and along a bent fold (crest_refinement.hpp, CrestRefineParams::cap_depth,
// fold_half_length_px, straight_within_px): the crest is the middle of the top's cap, and a point is kept
// only where the crest runs straight over the jaw's width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/engine/pickup/crest_refinement.hpp"

namespace weft {
namespace {

// Heights along x (constant along y): a fold 2 cm high with a flat top over x ∈ [40, 60] and flanks falling
// 2 mm per px beyond, and on that top a bump 0.5 mm high and 2 px wide at x = 43 (a wrinkle on a broad
// fold's top: the highest point, but not the middle of what the jaws close on).
Image<float> broad_top_with_a_bump() {
  Image<float> h(101, 41, 1, 0.0f);
  for (int y = 0; y < h.height(); ++y) {
    for (int x = 0; x < h.width(); ++x) {
      const double outside = std::max({0.0, 40.0 - x, x - 60.0});
      const double bump = 0.0005 * std::max(0.0, 1.0 - std::fabs(x - 43.0) / 2.0);
      h.at(x, y) = static_cast<float>(std::max(0.0, 0.02 - 0.002 * outside) + bump);
    }
  }
  return h;
}

// A rounded fold 1 cm high (≈ 2 mm per px across) whose crest runs along y at x = 50 up to y = 30 and then
// turns by 45° (x = 50 + (y − 30) beyond), ending at y = `end`.
Image<float> bent_fold(int end) {
  Image<float> h(101, 61, 1, 0.0f);
  for (int y = 0; y <= end; ++y) {
    const double crest_x = 50.0 + std::max(0, y - 30);
    for (int x = 0; x < h.width(); ++x) {
      const double d = 0.002 * (x - crest_x);
      h.at(x, y) = static_cast<float>(std::max(0.0, 0.01 - d * d / 0.02));
    }
  }
  return h;
}

ridge::CrestRefineParams jaw(float cap_depth) {
  ridge::CrestRefineParams params;
  params.half_window_sigmas = 3.0f;  // as engine::PileGraspParams
  params.smoothing_px = 1.0f;
  params.cap_depth = cap_depth;
  params.fold_half_length_px = 6.0f;
  params.straight_within_px = 0.6f;
  return params;
}

TEST(CrestTop, OnABroadTopTheCrestIsTheMiddleOfItsCapNotItsHighestPoint) {
  const Image<float> h = broad_top_with_a_bump();
  const ridge::RidgePoint p{48, 20, 0.01f, 6.0f, 1.0f, 0.0f};
  const std::vector<ridge::RidgePoint> middle = ridge::refine_to_crest(h.view(), {p}, jaw(0.002f));
  ASSERT_EQ(middle.size(), 1u);
  // The 2 mm cap: the flat top, and 1.5 mm down on the flanks beyond the bump's 0.5 mm (0.75 px each side).
  EXPECT_NEAR(middle[0].x + middle[0].offset_x, 50.0, 0.3);
  EXPECT_NEAR(middle[0].normal_x, 1.0f, 1e-3f);
  const std::vector<ridge::RidgePoint> highest = ridge::refine_to_crest(h.view(), {p}, jaw(0.0f));
  ASSERT_EQ(highest.size(), 1u);
  EXPECT_NEAR(highest[0].x + highest[0].offset_x, 43.0, 0.5);
}

TEST(CrestTop, APointIsKeptWhereTheCrestRunsStraightOverTheJawsWidthOnly) {
  const Image<float> h = bent_fold(50);
  const ridge::RidgePoint straight{51, 15, 0.01f, 3.0f, 1.0f, 0.0f};
  const std::vector<ridge::RidgePoint> kept = ridge::refine_to_crest(h.view(), {straight}, jaw(0.002f));
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR(kept[0].x + kept[0].offset_x, 50.0, 0.25);
  EXPECT_EQ(kept[0].y, 15);
  EXPECT_NEAR(kept[0].normal_x, 1.0f, 1e-3f);
  // Beyond the bend the crest runs straight again, at 45°: from a normal 15° off, the fitted one follows it.
  const ridge::RidgePoint turned{63, 43, 0.01f, 3.0f, std::cos(-0.5236f), std::sin(-0.5236f)};
  const std::vector<ridge::RidgePoint> along = ridge::refine_to_crest(h.view(), {turned}, jaw(0.002f));
  ASSERT_EQ(along.size(), 1u);
  EXPECT_NEAR(std::fabs(along[0].normal_x), std::sqrt(0.5f), 0.02f);
  EXPECT_NEAR(std::fabs(along[0].normal_y), std::sqrt(0.5f), 0.02f);

  // At the bend no straight jaw lies along the crest; near the fold's end the crest stops within the jaw.
  const ridge::RidgePoint at_bend{50, 30, 0.01f, 3.0f, 1.0f, 0.0f};
  EXPECT_TRUE(ridge::refine_to_crest(h.view(), {at_bend}, jaw(0.002f)).empty());
  const Image<float> ending = bent_fold(17);  // 2 px beyond the point, inside the jaw's ±6 px
  EXPECT_TRUE(ridge::refine_to_crest(ending.view(), {straight}, jaw(0.002f)).empty());
  // Without the check both stay.
  ridge::CrestRefineParams unjudged = jaw(0.002f);
  unjudged.straight_within_px = 0;
  EXPECT_EQ(ridge::refine_to_crest(h.view(), {at_bend}, unjudged).size(), 1u);
  EXPECT_EQ(ridge::refine_to_crest(ending.view(), {straight}, unjudged).size(), 1u);
}

// Points on both parts of the bent fold, some kept and some dropped: one thread and seven give the same
// points to the bit, in the same order.
TEST(CrestTop, TheRefinedPointsDoNotDependOnTheThreadCount) {
  const Image<float> h = bent_fold(50);
  std::vector<ridge::RidgePoint> points;
  for (int y = 4; y < 48; y += 2) points.push_back({50 + std::max(0, y - 30) + y % 3 - 1, y, 0.01f, 3.0f, 1.0f, 0.0f});
  ExecutionContext one, seven;
  one.threads = 1;
  seven.threads = 7;
  const std::vector<ridge::RidgePoint> serial = ridge::refine_to_crest(h.view(), points, jaw(0.002f), one);
  const std::vector<ridge::RidgePoint> parallel = ridge::refine_to_crest(h.view(), points, jaw(0.002f), seven);
  ASSERT_GT(serial.size(), 4u);
  ASSERT_LT(serial.size(), points.size());  // the bend drops some
  ASSERT_EQ(parallel.size(), serial.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(parallel[i].x, serial[i].x) << i;
    EXPECT_EQ(parallel[i].y, serial[i].y) << i;
    EXPECT_EQ(std::memcmp(&parallel[i].offset_x, &serial[i].offset_x, sizeof(float)), 0) << i;
    EXPECT_EQ(std::memcmp(&parallel[i].offset_y, &serial[i].offset_y, sizeof(float)), 0) << i;
    EXPECT_EQ(std::memcmp(&parallel[i].normal_x, &serial[i].normal_x, sizeof(float)), 0) << i;
    EXPECT_EQ(std::memcmp(&parallel[i].normal_y, &serial[i].normal_y, sizeof(float)), 0) << i;
  }
}

TEST(CrestTop, NegativeCapFoldLengthOrStraightnessIsRejected) {
  const Image<float> h = bent_fold(50);
  const ridge::RidgePoint p{51, 15, 0.01f, 3.0f, 1.0f, 0.0f};
  for (int which = 0; which < 3; ++which) {
    ridge::CrestRefineParams bad = jaw(0.002f);
    (which == 0 ? bad.cap_depth : which == 1 ? bad.fold_half_length_px : bad.straight_within_px) = -1.0f;
    EXPECT_THROW(ridge::refine_to_crest(h.view(), {p}, bad), Error) << which;
  }
}

}  // namespace
}  // namespace weft
