// Peer check: weft's integral images against OpenCV's cv::integral on the same data.
// Integer sums must be equal exactly. Double sums from float input may differ in rounding, because OpenCV
// associates its additions differently; the bound is the classic one for a sum of n terms in any order,
// |Δ| ≤ n·ε·Σ|x| with n = x + y (the additions on any path to entry (x, y)) and Σ|x| from a table of |x|.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/integral.hpp"

namespace weft {
namespace {

TEST(IntegralPeerOpenCV, Uint8To32BitSumsAreIdentical) {
  harness::CaseRandom random(5);
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1, 1}, std::pair{997, 3}, std::pair{33, 301}}) {
    cv::Mat src(h, w, CV_8U);
    Image<std::uint8_t> image(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        image.at(x, y) = src.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(random.integer(0, 255));
    cv::Mat expected;
    cv::integral(src, expected, CV_32S);
    const Image<std::int32_t> table = integral::compute<std::int32_t>(image.view());
    int differing = 0;
    for (int y = 0; y <= h; ++y)
      for (int x = 0; x <= w; ++x) differing += table.at(x, y) != expected.at<std::int32_t>(y, x);
    EXPECT_EQ(differing, 0) << w << "x" << h;
  }
}

TEST(IntegralPeerOpenCV, FloatToDoubleWithinTheSummationBound) {
  harness::CaseRandom random(6);
  const int w = 641, h = 479;
  cv::Mat src(h, w, CV_32F);
  Image<float> image(w, h);
  Image<float> magnitude(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto v = static_cast<float>(random.uniform(-1.0, 1.0) * std::pow(10.0, random.integer(-6, 6)));
      image.at(x, y) = src.at<float>(y, x) = v;
      magnitude.at(x, y) = std::abs(v);
    }
  }
  cv::Mat expected;
  cv::integral(src, expected, CV_64F);
  const Image<double> table = integral::compute<double>(image.view());
  const Image<double> abs_table = integral::compute<double>(magnitude.view());
  const double eps = std::numeric_limits<double>::epsilon();
  double worst_ratio = 0;  // observed error / allowed error
  for (int y = 0; y <= h; ++y) {
    for (int x = 0; x <= w; ++x) {
      const double allowed = (x + y) * eps * abs_table.at(x, y);
      const double error = std::abs(table.at(x, y) - expected.at<double>(y, x));
      ASSERT_LE(error, allowed) << "at " << x << "," << y;
      if (allowed > 0) worst_ratio = std::max(worst_ratio, error / allowed);
    }
  }
  RecordProperty("worst_error_over_bound", std::to_string(worst_ratio));
}

TEST(IntegralPeerOpenCV, MultiPlaneEqualsOneCallPerPlane) {
  harness::CaseRandom random(8);
  const int w = 160, h = 120, planes = 13;
  Image<std::uint8_t> image(w, h, planes);
  for (int p = 0; p < planes; ++p)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) image.at(x, y, p) = static_cast<std::uint8_t>(random.integer(0, 255));
  const Image<double> table = integral::compute<double>(image.view());
  for (int p = 0; p < planes; ++p) {
    cv::Mat plane(h, w, CV_8U, image.data() + static_cast<std::size_t>(p) * w * h);
    cv::Mat expected;
    cv::integral(plane, expected, CV_64F);
    for (int y = 0; y <= h; ++y)
      for (int x = 0; x <= w; ++x) ASSERT_EQ(table.at(x, y, p), expected.at<double>(y, x)) << "plane " << p;
  }
}

}  // namespace
}  // namespace weft
