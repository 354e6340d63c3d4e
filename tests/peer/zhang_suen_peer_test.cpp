// Peer checks of Zhang-Suen thinning against OpenCV's cv::ximgproc::thinning(THINNING_ZHANGSUEN) and
// against scikit-image's expected skeleton of bw_text (../shared/data/skimage/, BSD-3-Clause).
//
// weft's reference matches OpenCV exactly, with one documented difference: OpenCV never deletes a pixel on
// the image border (its loops run over rows and columns 1 … n-2), while weft treats the outside as
// background and thins border pixels too. OpenCV's per-neighbourhood deletion rules are exactly conditions
// (a)–(d) / (c')–(d') of Zhang & Suen 1984 (checked below by thinning each of the 256 3×3 patterns framed
// in background), so on any image whose border is background the results are identical.
//
// scikit-image differs by design: its skeletonize(method="zhang") frames the image in background like weft,
// but its lookup table departs from the 1984 conditions in 25 of the 256 neighbourhoods — it also deletes
// staircase pixels whose N and E (or S and W, …) neighbours are set with the corner between them clear
// (A = 2, which the 1984 rule keeps), and keeps some two-neighbour end pixels that the 1984 rule deletes.
// Its skeletons are therefore thinner. On bw_text the difference is 1312 pixels (weft and OpenCV 8008,
// scikit-image 7644), which the test asserts.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/ximgproc.hpp>
#include <string>

#include "weft/harness/check/zhang_suen_cases.hpp"
#include "weft/io/image_io.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft {
namespace {

const std::string skimage_dir = std::string(WEFT_TEST_DATA_DIR) + "/skimage/";

ExecutionContext reference_only() {
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  return ctx;
}

cv::Mat opencv_thinning(const Image<std::uint8_t>& image) {
  cv::Mat src(image.height(), image.width(), CV_8U);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) src.at<std::uint8_t>(y, x) = image.at(x, y) != 0 ? 255 : 0;
  cv::Mat dst;
  cv::ximgproc::thinning(src, dst, cv::ximgproc::THINNING_ZHANGSUEN);
  return dst;
}

int differing_pixels(const Image<std::uint8_t>& weft_skeleton, const cv::Mat& other) {
  int n = 0;
  for (int y = 0; y < weft_skeleton.height(); ++y)
    for (int x = 0; x < weft_skeleton.width(); ++x)
      n += (weft_skeleton.at(x, y) != 0) != (other.at<std::uint8_t>(y, x) != 0);
  return n;
}

int foreground(const Image<std::uint8_t>& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += image.at(x, y) != 0;
  return n;
}

bool touches_border(const Image<std::uint8_t>& image) {
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y) != 0 && (x == 0 || y == 0 || x == image.width() - 1 || y == image.height() - 1)) return true;
  return false;
}

// bw_text.png with foreground = pixels equal to 0 (scikit-image's convention for this file).
Image<std::uint8_t> bw_text_foreground() {
  const Image<std::uint8_t> text = io::read_gray(skimage_dir + "bw_text.png");
  Image<std::uint8_t> binary(text.width(), text.height());
  for (int y = 0; y < text.height(); ++y)
    for (int x = 0; x < text.width(); ++x) binary.at(x, y) = text.at(x, y) == 0 ? 255 : 0;
  return binary;
}

// Every 3×3 pattern, framed in background so that OpenCV may delete any of its pixels: the rules agree.
TEST(ZhangSuenPeerOpenCV, IdenticalOnEveryThreeByThreePattern) {
  for (int pattern = 0; pattern < 256; ++pattern) {
    Image<std::uint8_t> image(5, 5);
    image.at(2, 2) = 255;
    const int dx[8] = {0, 1, 1, 1, 0, -1, -1, -1}, dy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};
    for (int k = 0; k < 8; ++k)
      if ((pattern >> k) & 1) image.at(2 + dx[k], 2 + dy[k]) = 255;
    EXPECT_EQ(differing_pixels(zhang_suen::thin(image.view(), reference_only()), opencv_thinning(image)), 0)
        << "neighbourhood pattern " << pattern;
  }
}

TEST(ZhangSuenPeerOpenCV, IdenticalOnRandomImagesWithABackgroundBorder) {
  harness::CaseRandom random(404);
  for (int i = 0; i < 25; ++i) {
    const harness::BinaryCase c = harness::random_binary_case(
        random, {static_cast<int>(random.integer(3, 160)), static_cast<int>(random.integer(3, 120))});
    Image<std::uint8_t> image(c.view.width, c.view.height);
    for (int y = 1; y + 1 < image.height(); ++y)
      for (int x = 1; x + 1 < image.width(); ++x) image.at(x, y) = c.view.at(x, y);
    EXPECT_EQ(differing_pixels(zhang_suen::thin(image.view()), opencv_thinning(image)), 0) << c.description;
  }
}

// The documented difference: OpenCV keeps every border pixel; weft thins it as if framed in background.
TEST(ZhangSuenPeerOpenCV, OpenCVNeverThinsTheBorder) {
  Image<std::uint8_t> full(30, 20, 1, 255);
  const cv::Mat cv_skeleton = opencv_thinning(full);
  const Image<std::uint8_t> weft_skeleton = zhang_suen::thin(full.view());
  int cv_border = 0, weft_border = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x)
      if (x == 0 || y == 0 || x == 29 || y == 19) {
        cv_border += cv_skeleton.at<std::uint8_t>(y, x) != 0;
        weft_border += weft_skeleton.at(x, y) != 0;
      }
  EXPECT_EQ(cv_border, 2 * (30 + 20) - 4);  // the whole frame survives in OpenCV
  EXPECT_LT(weft_border, 10);               // weft's skeleton of a rectangle reaches the border only at its ends
}

TEST(ZhangSuenPeerData, BwTextMatchesOpenCVExactlyAndDiffersFromScikitImageAsDocumented) {
  const Image<std::uint8_t> binary = bw_text_foreground();
  ASSERT_FALSE(touches_border(binary));  // so OpenCV's border rule plays no part here
  const Image<std::uint8_t> weft_skeleton = zhang_suen::thin(binary.view(), reference_only());
  const cv::Mat cv_skeleton = opencv_thinning(binary);
  EXPECT_EQ(differing_pixels(weft_skeleton, cv_skeleton), 0);
  EXPECT_EQ(foreground(weft_skeleton), 8008);

  const Image<std::uint8_t> expected = io::read_gray(skimage_dir + "bw_text_skeleton_from_npy.png");
  ASSERT_EQ(expected.width(), binary.width());
  ASSERT_EQ(expected.height(), binary.height());
  EXPECT_EQ(foreground(expected), 7644);
  int only_weft = 0, only_skimage = 0;
  for (int y = 0; y < expected.height(); ++y)
    for (int x = 0; x < expected.width(); ++x) {
      only_weft += weft_skeleton.at(x, y) != 0 && expected.at(x, y) == 0;
      only_skimage += weft_skeleton.at(x, y) == 0 && expected.at(x, y) != 0;
    }
  EXPECT_EQ(only_weft + only_skimage, 1312);
  EXPECT_EQ(only_weft - only_skimage, 8008 - 7644);
  RecordProperty("only_weft", only_weft);
  RecordProperty("only_skimage", only_skimage);
}

}  // namespace
}  // namespace weft
