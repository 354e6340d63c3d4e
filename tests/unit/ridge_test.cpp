// The ridge filter and its ridge points: input validation, the documented NaN handling, and synthetic folds
// of known crest, width and direction (seed 002 §III-A: ridge points on the crest, along the fold).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "weft/core/error.hpp"
#include "weft/harness/ridge_cases.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/ridge.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft {
namespace {

constexpr double pi = 3.14159265358979323846;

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
// fold's, and the crest is covered; the pruned points keep the same accuracy and are sparse.
TEST_P(SyntheticFold, RidgePointsLieOnTheCrestAlongTheFold) {
  const FoldCase c = GetParam();
  constexpr int width = 161, height = 121;
  const harness::Fold fold{80.3, 60.6, c.direction_deg, c.half_width_px, 0.03};
  Image<float> h(width, height, 1, 0.25f);
  harness::add_fold(h.view(), fold);
  harness::add_noise(h.view(), 0.0003, c.seed);
  const Image<float> maps = ridge::filter(h.view());
  const Image<std::uint8_t> ridges = ridge::suppress_non_maxima(maps.view(), 0.002f);

  const double a = c.direction_deg * pi / 180.0;
  const double normal_x = -std::sin(a), normal_y = std::cos(a);
  const double cos_10 = std::cos(10 * pi / 180.0);
  constexpr int margin = 20;
  int on_crest = 0;
  const auto inside = [&](int x, int y) { return x >= margin && y >= margin && x < width - margin && y < height - margin; };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (ridges.at(x, y) == 0 || !inside(x, y)) continue;
      EXPECT_LE(std::fabs(harness::crest_distance(fold, x, y)), 1.0) << "(" << x << "," << y << ")";
      const double cos_angle = std::fabs(maps.at(x, y, ridge::normal_x_plane) * normal_x +
                                         maps.at(x, y, ridge::normal_y_plane) * normal_y);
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

INSTANTIATE_TEST_SUITE_P(Folds, SyntheticFold,
                         testing::Values(FoldCase{0, 3, 1}, FoldCase{30, 4, 2}, FoldCase{77, 5, 3},
                                         FoldCase{90, 3, 4}, FoldCase{135, 6, 5}, FoldCase{161, 2.5, 6}),
                         [](const auto& fold) {
                           return "deg" + std::to_string(static_cast<int>(fold.param.direction_deg)) + "_width" +
                                  std::to_string(static_cast<int>(10 * fold.param.half_width_px));
                         });

// The simd schedule cuts the image into one strip per thread, each recomputing the rows of its neighbours
// it depends on; with 1 to 7 threads on a 211-row image (strips down to 30 rows, less than the 2r + 1 = 49
// rows σ = 8 reads) every plane must still be the reference's to the bit.
TEST(Ridge, SimdStripsMatchTheReferenceAtEveryThreadCount) {
  if (!backend_status(HotPath::ridge, Backend::simd).usable) GTEST_SKIP() << "simd backend not usable here";
  Image<float> h(83, 211, 1, 0.2f);
  harness::add_fold(h.view(), {40, 100, 30, 4, 0.05});
  harness::add_fold(h.view(), {20, 20, 100, 2, 0.03});
  harness::add_fold(h.view(), {70, 205, 0, 6, 0.04});  // across the last rows
  harness::add_noise(h.view(), 0.002, 9);
  for (int y = 60; y < 64; ++y) h.at(10, y) = std::numeric_limits<float>::quiet_NaN();
  const ridge::Params params{{1.5f, 3.0f, 8.0f}};
  ExecutionContext reference;
  reference.backend = Backend::reference;
  const Image<float> expected = ridge::filter(h.view(), params, reference);
  for (int threads = 1; threads <= 7; ++threads) {
    ExecutionContext ctx;
    ctx.backend = Backend::simd;
    ctx.threads = threads;
    const Image<float> maps = ridge::filter(h.view(), params, ctx);
    EXPECT_EQ(std::memcmp(maps.data(), expected.data(), sizeof(float) * 83 * 211 * ridge::plane_count), 0)
        << threads << " threads";
  }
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
