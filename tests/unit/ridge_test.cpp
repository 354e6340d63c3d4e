// The ridge filter and its ridge points: input validation, the documented NaN handling, and synthetic folds
// of known crest, width and direction (seed 002 §III-A: ridge points on the crest, along the fold).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/engine/pickup/crest_refinement.hpp"
#include "weft/harness/check/ridge_cases.hpp"
#include "weft/kernels/ridge.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft {
namespace {

ErrorCode error_of(ConstImageView<float> height, const ridge::Params& params = {}) {
  try {
    (void)ridge::filter(height, params);
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no weft::Error";
  return ErrorCode::device_failure;
}

TEST(Ridge, RejectsBadInput) {
  EXPECT_EQ(error_of(ConstImageView<float>{}), ErrorCode::invalid_argument);
  const Image<float> tiny(4, 40);
  EXPECT_EQ(error_of(tiny.view()), ErrorCode::invalid_argument);
  const Image<float> two_planes(20, 20, 2);
  EXPECT_EQ(error_of(two_planes.view()), ErrorCode::invalid_argument);
  Image<float> infinite(20, 20);
  infinite.at(3, 4) = std::numeric_limits<float>::infinity();
  EXPECT_EQ(error_of(infinite.view()), ErrorCode::invalid_argument);
  Image<float> huge(20, 20);
  huge.at(3, 4) = 2 * ridge::max_abs_height;
  EXPECT_EQ(error_of(huge.view()), ErrorCode::invalid_argument);
  const Image<float> fine(20, 20);
  EXPECT_EQ(error_of(fine.view(), ridge::Params{{}}), ErrorCode::invalid_argument);
  EXPECT_EQ(error_of(fine.view(), ridge::Params{{0.25f}}), ErrorCode::invalid_argument);
  EXPECT_EQ(error_of(fine.view(), ridge::Params{std::vector<float>(ridge::max_scales + 1, 2.0f)}),
            ErrorCode::invalid_argument);
  EXPECT_EQ(error_of(fine.view(), ridge::Params{{2.0f}, -1}), ErrorCode::invalid_argument);
  EXPECT_EQ(error_of(fine.view(), ridge::Params{{2.0f}, ridge::max_pyramid_levels + 1}), ErrorCode::invalid_argument);
  Image<float> wrong_maps(20, 19, ridge::plane_count);
  EXPECT_THROW(ridge::filter(fine.view(), wrong_maps.view()), Error);
}

TEST(Ridge, HolesGiveNoResponse) {
  Image<float> height(60, 50, 1, 0.1f);
  harness::add_fold(height.view(), {30, 25, 90, 3, 0.05});
  height.at(30, 25) = std::numeric_limits<float>::quiet_NaN();
  const Image<float> maps = ridge::filter(height.view());
  for (int p = 0; p < ridge::plane_count; ++p) EXPECT_EQ(maps.at(30, 25, p), 0.0f);
  EXPECT_GT(maps.at(30, 10, ridge::response_plane), 0.0f);  // the rest of the crest still responds
}

TEST(Ridge, FlatInputHasNoRidges) {
  const Image<float> height(40, 30, 1, 0.7f);
  const Image<float> maps = ridge::filter(height.view());
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) EXPECT_EQ(maps.at(x, y, ridge::response_plane), 0.0f);
  }
  EXPECT_TRUE(ridge::prune(maps.view(), ridge::suppress_non_maxima(maps.view()).view()).empty());
}

struct FoldCase {
  double direction_deg;
  double half_width_px;
  std::uint64_t seed;
};

class SyntheticFold : public testing::TestWithParam<FoldCase> {};

// Every ridge pixel away from the borders lies within 1 px of the crest, its normal within 10° of the
// fold's, and the crest is covered; the pruned points keep the same accuracy and are sparse. So at full
// resolution and with the scales on the pyramid's level 1.
void expect_on_the_crest(const FoldCase& c, int pyramid_levels) {
  constexpr int width = 161, height = 121;
  const harness::Fold fold{80.3, 60.6, c.direction_deg, c.half_width_px, 0.03};
  Image<float> h(width, height, 1, 0.25f);
  harness::add_fold(h.view(), fold);
  harness::add_noise(h.view(), 0.0003, c.seed);
  const Image<float> maps = ridge::filter(h.view(), ridge::Params{ridge::Params{}.sigmas, pyramid_levels});
  const Image<std::uint8_t> ridges = ridge::suppress_non_maxima(maps.view(), 0.002f);

  const double a = c.direction_deg * std::numbers::pi / 180.0;
  const double normal_x = -std::sin(a), normal_y = std::cos(a);
  const double cos_10 = std::cos(10 * std::numbers::pi / 180.0);
  constexpr int margin = 20;
  int on_crest = 0;
  const auto inside = [&](int x, int y) {
    return x >= margin && y >= margin && x < width - margin && y < height - margin;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (ridges.at(x, y) == 0 || !inside(x, y)) continue;
      EXPECT_LE(std::fabs(harness::crest_distance(fold, x, y)), 1.0) << "(" << x << "," << y << ")";
      const double cos_angle =
          std::fabs(maps.at(x, y, ridge::normal_x_plane) * normal_x + maps.at(x, y, ridge::normal_y_plane) * normal_y);
      EXPECT_GE(cos_angle, cos_10) << "(" << x << "," << y << ")";
      ++on_crest;
    }
  }
  // The crest crosses the inner window over at least 80 px; most of it must be found.
  EXPECT_GE(on_crest, 50);

  const std::vector<ridge::RidgePoint> points = ridge::prune(maps.view(), ridges.view());
  int inner_points = 0;
  for (const ridge::RidgePoint& p : points) {
    if (!inside(p.x, p.y)) continue;
    ++inner_points;
    EXPECT_LE(std::fabs(harness::crest_distance(fold, p.x, p.y)), 1.0);
  }
  EXPECT_GE(inner_points, 1);
  EXPECT_LE(inner_points, on_crest / 4);  // sparse: a kept point deletes its similar neighbours
}

TEST_P(SyntheticFold, RidgePointsLieOnTheCrestAlongTheFold) { expect_on_the_crest(GetParam(), 0); }

TEST_P(SyntheticFold, RidgePointsOfThePyramidLieOnTheCrestAlongTheFold) { expect_on_the_crest(GetParam(), 1); }

INSTANTIATE_TEST_SUITE_P(Folds, SyntheticFold,
                         testing::Values(FoldCase{0, 3, 1}, FoldCase{30, 4, 2}, FoldCase{77, 5, 3}, FoldCase{90, 3, 4},
                                         FoldCase{135, 6, 5}, FoldCase{161, 2.5, 6}),
                         [](const auto& fold) {
                           return "deg" + std::to_string(static_cast<int>(fold.param.direction_deg)) + "_width" +
                                  std::to_string(static_cast<int>(10 * fold.param.half_width_px));
                         });

// The default scales with no pyramid level: eq. (1) exactly as the paper states it.
const ridge::Params full_resolution{ridge::Params{}.sigmas, 0};

// A straight tent along y, crest at x = crest_x, its left flank falling `ratio` times faster than its right.
Image<float> asymmetric_tent(double crest_x, double ratio, double right_slope) {
  Image<float> h(161, 61, 1, 0.0f);
  for (int y = 0; y < h.height(); ++y) {
    for (int x = 0; x < h.width(); ++x) {
      const double d = x - crest_x;
      h.at(x, y) = static_cast<float>(std::max(0.0, 0.04 - (d < 0 ? -ratio * right_slope * d : right_slope * d)));
    }
  }
  return h;
}

// A straight tent along y whose flanks fall `ratio` times faster on the left than on the right (height per
// px): eq. (1) takes the smaller flank slope σ to either side, so its maximum moves off the crest towards the
// gentler flank — the "biased fold locations when folds were asymmetric" of seed 002 §VII-B, and the bias
// the rendered folds of tests/pipeline/ridge_rendered_test.cpp show. Measured: 0.3, 1.7 and 2.7 px for
// ratios 1, 2 and 3 (the crest lies at x = 80.3), every scale at full resolution, where the bias is whole
// (the default level-1 pyramid's smoother coarse response halves it at ratio 3: 1.7 px).
TEST(SyntheticFold, AsymmetricFlanksBiasTheRidgeTowardsTheGentlerOne) {
  constexpr double crest_x = 80.3, right_slope = 0.004;
  for (const double ratio : {1.0, 2.0, 3.0}) {
    const Image<float> h = asymmetric_tent(crest_x, ratio, right_slope);
    const Image<float> maps = ridge::filter(h.view(), full_resolution);
    const Image<std::uint8_t> ridges = ridge::suppress_non_maxima(maps.view(), 0.002f);
    for (int y = 20; y < 41; ++y) {
      int found = 0;
      for (int x = 60; x < 100; ++x) {
        if (ridges.at(x, y) == 0) continue;
        ++found;
        const double shift = x - crest_x;  // positive: towards the gentler right flank
        if (ratio == 1.0)
          EXPECT_LE(std::fabs(shift), 1.0) << "ratio 1, (" << x << "," << y << ")";
        else
          EXPECT_TRUE(shift >= 1.0 && shift <= ratio) << "ratio " << ratio << ": shift " << shift;
        EXPECT_GE(std::fabs(maps.at(x, y, ridge::normal_x_plane)), std::cos(10 * std::numbers::pi / 180.0));
      }
      EXPECT_EQ(found, 1) << "ratio " << ratio << ", row " << y;
    }
  }
}

// The same tents after crest refinement (seed 002 §III: the grasp is at the fold's top): the pruned points,
// biased by 1.7 and 2.7 px above at full resolution, move back towards the crest. Measured: 0.0, 0.88 and 1.34 px for
// ratios 1, 2 and 3, normals within 1° of the fold's; what is left is the 2 px smoothing of the profile
// (crest_refinement.hpp) acting on the tent's sharp kink, which a rounded fold top does not have. Checked:
// within 1 px for ratios 1 and 2, and for ratio 3 within 1.5 px and under half the unrefined bias.
TEST(SyntheticFold, CrestRefinementMovesTheBiasedPointsBackOntoTheCrest) {
  constexpr double crest_x = 80.3;
  for (const double ratio : {1.0, 2.0, 3.0}) {
    const Image<float> h = asymmetric_tent(crest_x, ratio, 0.004);
    const Image<float> maps = ridge::filter(h.view(), full_resolution);
    const std::vector<ridge::RidgePoint> pruned =
        ridge::prune(maps.view(), ridge::suppress_non_maxima(maps.view(), 0.002f).view());
    const std::vector<ridge::RidgePoint> refined = ridge::refine_to_crest(h.view(), pruned);
    double worst_before = 0, worst_after = 0;
    int inner = 0;
    for (const ridge::RidgePoint& p : pruned) {
      if (p.y >= 10 && p.y <= 50) worst_before = std::max(worst_before, std::fabs(p.x - crest_x));
    }
    for (const ridge::RidgePoint& p : refined) {
      EXPECT_LE(std::fabs(p.offset_x), 0.5f);
      EXPECT_LE(std::fabs(p.offset_y), 0.5f);
      if (p.y < 10 || p.y > 50) continue;  // away from the image's top and bottom rows
      ++inner;
      EXPECT_GE(std::fabs(p.normal_x), std::cos(std::numbers::pi / 180.0))
          << "ratio " << ratio << ": the fold runs along y";
      worst_after = std::max(worst_after, std::fabs(p.x + p.offset_x - crest_x));
    }
    EXPECT_GE(inner, 1) << "ratio " << ratio;
    if (ratio < 2.5) {
      EXPECT_LE(worst_after, 1.0) << "ratio " << ratio;
    } else {
      EXPECT_LE(worst_after, 1.5) << "ratio " << ratio;
      EXPECT_LE(worst_after, 0.5 * worst_before) << "ratio " << ratio;
    }
    if (ratio > 1) {
      EXPECT_GE(worst_before, 1.0) << "ratio " << ratio << ": the unrefined points are biased";
    }
  }
}

// A point on a slope whose height keeps rising to the window's edge has no fold top near it and is dropped;
// NaN holes in the profile are skipped, and a maximum beside a hole is not trusted (dropped too).
TEST(CrestRefinement, DropsPointsWithoutAnInteriorMaximumAndSkipsHoles) {
  Image<float> slope(60, 40, 1, 0.0f);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 60; ++x) slope.at(x, y) = 0.001f * static_cast<float>(x);
  }
  const ridge::RidgePoint on_slope{30, 20, 0.01f, 3.0f, 1.0f, 0.0f};
  EXPECT_TRUE(ridge::refine_to_crest(slope.view(), {on_slope}).empty());

  Image<float> tent = asymmetric_tent(80.3, 2.0, 0.004);
  for (int y = 0; y < tent.height(); ++y) tent.at(76, y) = std::numeric_limits<float>::quiet_NaN();  // a hole across
  const ridge::RidgePoint off_crest{78, 30, 0.01f, 4.0f, 1.0f, 0.0f};
  const std::vector<ridge::RidgePoint> refined = ridge::refine_to_crest(tent.view(), {off_crest});
  ASSERT_EQ(refined.size(), 1u);
  EXPECT_LE(std::fabs(refined[0].x + refined[0].offset_x - 80.3), 1.0);
  EXPECT_EQ(refined[0].y, 30);
  for (int y = 0; y < tent.height(); ++y) tent.at(81, y) = std::numeric_limits<float>::quiet_NaN();  // beside the top
  EXPECT_TRUE(ridge::refine_to_crest(tent.view(), {off_crest}).empty());

  // Deterministic, and bad input is named.
  EXPECT_EQ(ridge::refine_to_crest(slope.view(), {}).size(), 0u);
  EXPECT_THROW(ridge::refine_to_crest(slope.view(), {{30, 20, 0.01f, 0.0f, 1.0f, 0.0f}}), Error);
  EXPECT_THROW(ridge::refine_to_crest(slope.view(), {on_slope}, {0.0f, 1.0f, 0.5f, 0.5f}), Error);
  EXPECT_THROW(ridge::refine_to_crest(Image<float>(4, 4, 2, 0.0f).view(), {on_slope}), Error);
}

TEST(RidgePoints, PruneKeepsTheStrongestAndRejectsBadParameters) {
  Image<float> h(120, 100, 1, 0.0f);
  harness::add_fold(h.view(), {60, 30, 0, 3, 0.02});
  harness::add_fold(h.view(), {60, 70, 0, 3, 0.04});
  const Image<float> maps = ridge::filter(h.view());
  const Image<std::uint8_t> ridges = ridge::suppress_non_maxima(maps.view());
  const std::vector<ridge::RidgePoint> points = ridge::prune(maps.view(), ridges.view());
  ASSERT_FALSE(points.empty());
  for (std::size_t i = 1; i < points.size(); ++i) EXPECT_GE(points[i - 1].response, points[i].response);
  EXPECT_NEAR(points.front().y, 70, 1);  // the higher fold is the strongest
  EXPECT_THROW(ridge::prune(maps.view(), ridges.view(), {-1, 1.5f, 20}), Error);
  EXPECT_THROW(ridge::suppress_non_maxima(maps.view(), -1), Error);
  EXPECT_THROW(ridge::suppress_non_maxima(h.view()), Error);
}

}  // namespace
}  // namespace weft
