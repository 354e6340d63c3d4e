// The ridge filter's building blocks against OpenCV: the spec's Gaussian (step 1) against cv::GaussianBlur,
// its Sobel slopes (step 2) against cv::Sobel and its pyramid reduction (step P) against cv::pyrDown, all with
// a replicate border. The fast backends equal the
// reference to the bit (weft check ridge), so the reference stands for all three here.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "weft/core/gaussian_kernel.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/reference/ridge.hpp"

namespace weft {
namespace {

cv::Mat to_mat(const Image<float>& image) {
  cv::Mat mat(image.height(), image.width(), CV_32F);
  for (int y = 0; y < mat.rows; ++y) std::copy_n(image.view().row(y), mat.cols, mat.ptr<float>(y));
  return mat;
}

Image<float> random_image(int width, int height, std::uint64_t seed) {
  harness::CaseRandom random(seed);
  Image<float> image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at(x, y) = static_cast<float>(random.uniform(-1.0, 1.0));
  }
  return image;
}

// Largest |weft − OpenCV| over the image, relative to the largest |input|: both sum the same float weights
// in different orders, so they differ by a few float roundings of the sum of |terms|.
double max_difference(const Image<float>& weft_out, const cv::Mat& cv_out) {
  double worst = 0;
  for (int y = 0; y < cv_out.rows; ++y) {
    for (int x = 0; x < cv_out.cols; ++x)
      worst = std::max(worst, std::fabs(double(weft_out.at(x, y)) - cv_out.at<float>(y, x)));
  }
  return worst;
}

TEST(RidgeOpenCv, GaussianMatchesGaussianBlur) {
  for (const float sigma : {0.5f, 1.3f, 2.0f, 3.0f, 4.0f, 6.0f, 11.0f}) {
    const Image<float> in = random_image(97, 61, 17 + static_cast<std::uint64_t>(sigma * 10));
    const int ksize = 2 * gaussian_radius(sigma) + 1;
    cv::Mat expected;
    cv::GaussianBlur(to_mat(in), expected, cv::Size(ksize, ksize), sigma, sigma, cv::BORDER_REPLICATE);
    // Inputs in [−1, 1]: a sum of 2r + 1 weighted terms, twice (rows, then columns).
    EXPECT_LT(max_difference(reference::ridge_gaussian(in.view(), sigma), expected), 4e-6) << "sigma " << sigma;
  }
}

TEST(RidgeOpenCv, SobelMatchesSobelOverEight) {
  const Image<float> in = random_image(83, 47, 5);
  Image<float> gx, gy;
  reference::ridge_sobel(in.view(), gx, gy);
  cv::Mat expected_x, expected_y;
  cv::Sobel(to_mat(in), expected_x, CV_32F, 1, 0, 3, 0.125, 0, cv::BORDER_REPLICATE);
  cv::Sobel(to_mat(in), expected_y, CV_32F, 0, 1, 3, 0.125, 0, cv::BORDER_REPLICATE);
  EXPECT_LT(max_difference(gx, expected_x), 1e-6);
  EXPECT_LT(max_difference(gy, expected_y), 1e-6);
}

// Step P is pyrDown's [1 4 6 4 1] / 16 blur kept at the even pixels, into ceil(W / 2) × ceil(H / 2); odd
// and even sizes both.
TEST(RidgeOpenCv, ReductionMatchesPyrDown) {
  for (const auto& [width, height] : {std::pair{97, 61}, std::pair{64, 48}, std::pair{5, 6}}) {
    const Image<float> in = random_image(width, height, 23 + static_cast<std::uint64_t>(width));
    cv::Mat expected;
    cv::pyrDown(to_mat(in), expected, cv::Size((width + 1) / 2, (height + 1) / 2), cv::BORDER_REPLICATE);
    const Image<float> reduced = reference::ridge_reduce(in.view());
    ASSERT_EQ(reduced.width(), expected.cols);
    ASSERT_EQ(reduced.height(), expected.rows);
    // Inputs in [−1, 1]: five weighted terms, twice.
    EXPECT_LT(max_difference(reduced, expected), 1e-6) << width << "x" << height;
  }
}

}  // namespace
}  // namespace weft
