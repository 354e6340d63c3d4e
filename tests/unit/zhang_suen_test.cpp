// Zhang-Suen thinning: the properties of Zhang & Suen 1984 that a skeleton must have, written once and run
// for every usable backend, and every bad input refused with weft::Error.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "../usable_backend_test.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/zhang_suen_cases.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft {
namespace {

int foreground(const Image<std::uint8_t>& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) != 0;
  return n;
}

// 8-connected components of the foreground (or, with background = true, 4-connected ones of the
// background, the dual connectivity), by flood fill.
int components(const Image<std::uint8_t>& image, bool background = false) {
  const int w = image.width(), h = image.height();
  std::vector<char> seen(static_cast<std::size_t>(w) * h, 0);
  int count = 0;
  for (int y0 = 0; y0 < h; ++y0) {
    for (int x0 = 0; x0 < w; ++x0) {
      if ((image.at(x0, y0) != 0) == background || seen[y0 * w + x0]) continue;
      ++count;
      std::vector<std::pair<int, int>> stack{{x0, y0}};
      seen[y0 * w + x0] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (background && dx != 0 && dy != 0) continue;
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || seen[ny * w + nx]) continue;
            if ((image.at(nx, ny) != 0) == background) continue;
            seen[ny * w + nx] = 1;
            stack.emplace_back(nx, ny);
          }
        }
      }
    }
  }
  return count;
}

bool has_2x2_block(const Image<std::uint8_t>& image) {
  for (int y = 0; y + 1 < image.height(); ++y)
    for (int x = 0; x + 1 < image.width(); ++x)
      if (image.at(x, y) && image.at(x + 1, y) && image.at(x, y + 1) && image.at(x + 1, y + 1)) return true;
  return false;
}

class ZhangSuenProperties : public UsableBackendTest<HotPath::zhang_suen> {
 protected:
  void SetUp() override {
    UsableBackendTest::SetUp();
    ctx_.backend = GetParam();
  }
  Image<std::uint8_t> thin(const Image<std::uint8_t>& image, int* iterations = nullptr) {
    Image<std::uint8_t> skeleton(image.width(), image.height());
    const int n = zhang_suen::thin(image.view(), skeleton.view(), ctx_);
    if (iterations != nullptr) *iterations = n;
    return skeleton;
  }
  ExecutionContext ctx_;
};

TEST_P(ZhangSuenProperties, SkeletonIsASubsetOfTheInputAndIdempotent) {
  harness::CaseRandom random(31);
  for (int i = 0; i < 12; ++i) {
    const harness::BinaryCase c = harness::random_binary_case(
        random, {static_cast<int>(random.integer(1, 90)), static_cast<int>(random.integer(1, 90))});
    Image<std::uint8_t> input(c.view.width, c.view.height);
    for (int y = 0; y < input.height(); ++y)
      for (int x = 0; x < input.width(); ++x) input.at(x, y) = c.view.at(x, y);
    const Image<std::uint8_t> skeleton = thin(input);
    for (int y = 0; y < input.height(); ++y) {
      for (int x = 0; x < input.width(); ++x) {
        ASSERT_TRUE(skeleton.at(x, y) == 0 || skeleton.at(x, y) == zhang_suen::skeleton_value) << c.description;
        ASSERT_TRUE(skeleton.at(x, y) == 0 || input.at(x, y) != 0) << c.description << " at " << x << "," << y;
      }
    }
    int again = -1;
    EXPECT_EQ(thin(skeleton, &again), skeleton) << c.description;
    EXPECT_EQ(again, 0) << c.description;
  }
}

TEST_P(ZhangSuenProperties, OnePixelLinesStay) {
  Image<std::uint8_t> lines(70, 40);
  for (int x = 3; x < 60; ++x) lines.at(x, 5) = 255;            // horizontal
  for (int y = 10; y < 38; ++y) lines.at(66, y) = 255;          // vertical
  for (int t = 0; t < 25; ++t) lines.at(5 + t, 12 + t) = 255;   // diagonal
  for (int t = 0; t < 25; ++t) lines.at(60 - t, 12 + t) = 255;  // anti-diagonal
  int iterations = -1;
  EXPECT_EQ(thin(lines, &iterations), lines);
  EXPECT_EQ(iterations, 0);
}

TEST_P(ZhangSuenProperties, FilledRectangleThinsToAThinConnectedCurve) {
  Image<std::uint8_t> rect(60, 30);
  for (int y = 5; y < 20; ++y)
    for (int x = 4; x < 54; ++x) rect.at(x, y) = 1;
  int iterations = 0;
  const Image<std::uint8_t> skeleton = thin(rect, &iterations);
  EXPECT_GT(iterations, 0);
  EXPECT_GT(foreground(skeleton), 0);
  EXPECT_LT(foreground(skeleton), 50 + 15);  // about the rectangle's length, never its area
  EXPECT_FALSE(has_2x2_block(skeleton));
  EXPECT_EQ(components(skeleton), 1);
}

// Thinning keeps topology: a ring stays one closed curve around its hole, separate discs stay separate.
TEST_P(ZhangSuenProperties, RingStaysAClosedCurveAndDiscsStaySeparate) {
  Image<std::uint8_t> image(120, 80);
  harness::fill_disc(image.view(), 40, 40, 30, 255);
  harness::fill_disc(image.view(), 40, 40, 18, 0);  // the ring's hole
  harness::fill_disc(image.view(), 95, 20, 12, 255);
  harness::fill_disc(image.view(), 95, 60, 9, 200);
  const Image<std::uint8_t> skeleton = thin(image);
  EXPECT_EQ(components(image), 3);
  EXPECT_EQ(components(skeleton), 3);
  EXPECT_EQ(components(image, true), 2);  // outside, and the ring's hole
  EXPECT_EQ(components(skeleton, true), 2);
  EXPECT_FALSE(has_2x2_block(skeleton));
}

// A known trait of the 1984 algorithm, pinned so no backend "fixes" it: a 2×2 square meets every deletion
// condition of the first sub-iteration at once and vanishes. A single pixel (B = 0) stays.
TEST_P(ZhangSuenProperties, TwoByTwoSquareVanishesSinglePixelStays) {
  Image<std::uint8_t> square(6, 6);
  square.at(2, 2) = square.at(3, 2) = square.at(2, 3) = square.at(3, 3) = 255;
  int iterations = 0;
  EXPECT_EQ(foreground(thin(square, &iterations)), 0);
  EXPECT_EQ(iterations, 1);
  Image<std::uint8_t> dot(1, 1, 1, 9);
  EXPECT_EQ(thin(dot).at(0, 0), zhang_suen::skeleton_value);
}

// Outside the image is background: a full image thins like a rectangle drawn inside a larger one.
TEST_P(ZhangSuenProperties, BorderPixelsAreThinnedAsIfFramedByBackground) {
  Image<std::uint8_t> full(23, 11, 1, 255);
  Image<std::uint8_t> framed(25, 13);
  for (int y = 1; y <= 11; ++y)
    for (int x = 1; x <= 23; ++x) framed.at(x, y) = 255;
  const Image<std::uint8_t> a = thin(full), b = thin(framed);
  for (int y = 0; y < 11; ++y)
    for (int x = 0; x < 23; ++x) ASSERT_EQ(a.at(x, y), b.at(x + 1, y + 1)) << x << "," << y;
  EXPECT_LT(foreground(a), 23 * 11 / 2);
}

TEST_P(ZhangSuenProperties, AnyNonZeroValueIsForegroundAndInPlaceWorks) {
  harness::CaseRandom random(8);
  Image<std::uint8_t> values(41, 37), binary(41, 37);
  for (int y = 0; y < 37; ++y)
    for (int x = 0; x < 41; ++x) {
      const bool on = (x - 20) * (x - 20) + (y - 18) * (y - 18) < 200 || random.chance(0.1);
      values.at(x, y) = on ? static_cast<std::uint8_t>(random.integer(1, 255)) : 0;
      binary.at(x, y) = on ? 255 : 0;
    }
  const Image<std::uint8_t> expected = thin(binary);
  EXPECT_EQ(thin(values), expected);
  zhang_suen::thin(values.view(), values.view(), ctx_);
  EXPECT_EQ(values, expected);
}

TEST_P(ZhangSuenProperties, BadInputIsRefused) {
  Image<std::uint8_t> image(8, 8), small(7, 8), planes(8, 8, 2);
  const auto code = [&](auto&& call) {
    try {
      call();
    } catch (const Error& e) {
      return std::string(to_string(e.code()));
    }
    return std::string("no error");
  };
  EXPECT_EQ(code([&] { zhang_suen::thin(ConstImageView<std::uint8_t>{}, image.view(), ctx_); }), "invalid argument");
  EXPECT_EQ(code([&] { zhang_suen::thin(ConstImageView<std::uint8_t>{}, ctx_); }), "invalid argument");
  EXPECT_EQ(code([&] { zhang_suen::thin(image.view(), small.view(), ctx_); }), "size mismatch");
  EXPECT_EQ(code([&] { zhang_suen::thin(image.view(), planes.view(), ctx_); }), "size mismatch");
  EXPECT_EQ(code([&] { zhang_suen::thin(planes.view(), image.view(), ctx_); }), "invalid argument");
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, ZhangSuenProperties,
                         testing::Values(Backend::reference, Backend::simd, Backend::opencl), backend_name);

}  // namespace
}  // namespace weft
