// weft_io: round trips of every format, every corrupt-file case rejected with the path in the message, and
// the real recorded frames (PCL grabber, CloPeMa, TUM, scikit-image; see shared/data/README.md).
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/core/error.hpp"
#include "weft/io/image_io.hpp"
#include "weft/io/mesh_io.hpp"
#include "weft/io/opencv_convert.hpp"
#include "weft/io/pcd_io.hpp"
#include "weft/io/pcl_convert.hpp"

namespace weft::io {
namespace {

namespace fs = std::filesystem;

std::string data_file(const std::string& relative) { return std::string(WEFT_TEST_DATA_DIR) + "/" + relative; }

const std::string grabber_frame = "pcl/grabber_sequences/frame_20121214T142255.814212";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Runs `action` and checks it throws weft::Error of `code` whose message names `path` and contains `words`.
void expect_error(const std::function<void()>& action, const std::string& path, const std::string& words,
                  ErrorCode code = ErrorCode::bad_file) {
  try {
    action();
    ADD_FAILURE() << "no weft::Error for " << path << " (expected one about '" << words << "')";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.code(), code) << message;
    EXPECT_NE(message.find(path), std::string::npos) << "message does not name the file: " << message;
    EXPECT_NE(message.find(words), std::string::npos) << "message does not say '" << words << "': " << message;
  }
}

// A fresh directory per test, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::path(::testing::TempDir()) / ("weft_io_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string temp(const std::string& name) const { return (dir_ / name).string(); }

  // A copy of `source` cut to its first `length` bytes.
  std::string truncated_copy(const std::string& source, std::size_t length, const std::string& name) const {
    const std::string cut = temp(name);
    write_bytes(cut, read_bytes(source).substr(0, length));
    return cut;
  }

 private:
  fs::path dir_;
};

template <class T>
Image<T> random_image(int width, int height, int planes, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, std::numeric_limits<T>::max());
  Image<T> image(width, height, planes);
  for (int p = 0; p < planes; ++p) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) image.at(x, y, p) = static_cast<T>(value(rng));
    }
  }
  image.at(0, 0, 0) = 0;  // both ends of the range
  image.at(width - 1, height - 1, planes - 1) = std::numeric_limits<T>::max();
  return image;
}

// Odd size, a few missing points, values of every magnitude a sensor gives.
OrganizedCloud random_cloud(int width, int height, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-5.0f, 5.0f);
  std::bernoulli_distribution missing(0.2);
  OrganizedCloud cloud(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (missing(rng)) continue;
      cloud.x.at(u, v) = coordinate(rng);
      cloud.y.at(u, v) = coordinate(rng) * 1e-3f;
      cloud.z.at(u, v) = std::abs(coordinate(rng)) + 0.1f;
    }
  }
  return cloud;
}

// Same missing points and bit-identical coordinates elsewhere.
void expect_same_cloud(const OrganizedCloud& expected, const OrganizedCloud& actual) {
  ASSERT_EQ(actual.width(), expected.width());
  ASSERT_EQ(actual.height(), expected.height());
  int mismatches = 0;
  for (int v = 0; v < expected.height(); ++v) {
    for (int u = 0; u < expected.width(); ++u) {
      if (expected.valid(u, v) != actual.valid(u, v)) {
        ++mismatches;
        continue;
      }
      if (!expected.valid(u, v)) continue;
      mismatches += expected.x.at(u, v) != actual.x.at(u, v) || expected.y.at(u, v) != actual.y.at(u, v) ||
                    expected.z.at(u, v) != actual.z.at(u, v);
    }
  }
  EXPECT_EQ(mismatches, 0);
}

int count_valid(const OrganizedCloud& cloud) {
  int valid = 0;
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) valid += cloud.valid(u, v);
  }
  return valid;
}

std::uint16_t median_nonzero(const Image<std::uint16_t>& depth) {
  std::vector<std::uint16_t> values;
  std::copy_if(depth.data(), depth.data() + depth.width() * depth.height(), std::back_inserter(values),
               [](std::uint16_t d) { return d != 0; });
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// ---- images ---------------------------------------------------------------------------------------------

TEST_F(IoTest, DepthPngRoundTripIsExact) {
  const Image<std::uint16_t> depth = random_image<std::uint16_t>(37, 23, 1, 1);
  const std::string path = temp("depth.png");
  write_depth_png(path, depth.view());
  EXPECT_EQ(read_bytes(path).substr(1, 3), "PNG");
  EXPECT_EQ(read_depth(path), depth);
}

TEST_F(IoTest, DepthPngIsPngWhateverTheExtension) {
  const Image<std::uint16_t> depth = random_image<std::uint16_t>(5, 3, 1, 2);
  const std::string path = temp("depth.tiff");
  write_depth_png(path, depth.view());
  EXPECT_EQ(read_bytes(path).substr(1, 3), "PNG");
  EXPECT_EQ(read_depth(path), depth);
}

TEST_F(IoTest, ColorPngRoundTripKeepsRgbOrder) {
  const Image<std::uint8_t> rgb = random_image<std::uint8_t>(31, 17, 3, 3);
  const std::string path = temp("color.png");
  write_color_png(path, rgb.view());
  EXPECT_EQ(read_color(path), rgb);

  // On disk the file must be a real RGB PNG: OpenCV reads it as BGR, so weft's R plane is its channel 2.
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(4, 5)[2], rgb.at(5, 4, 0));
  EXPECT_EQ(bgr.at<cv::Vec3b>(4, 5)[0], rgb.at(5, 4, 2));
}

TEST_F(IoTest, GrayPngRoundTripIsExact) {
  const Image<std::uint8_t> gray = random_image<std::uint8_t>(19, 11, 1, 4);
  const std::string path = temp("gray.png");
  write_gray_png(path, gray.view());
  EXPECT_EQ(read_gray(path), gray);
}

TEST_F(IoTest, ReadGrayAcceptsGreyStoredAsColourAndDropsAlpha) {
  // bw_text.png is 8-bit RGB with R = G = B, foreground 0 on 255; horse.png is RGBA, grey in RGB.
  const Image<std::uint8_t> text = read_gray(data_file("skimage/bw_text.png"));
  EXPECT_EQ(text.width(), 516);
  EXPECT_EQ(text.height(), 333);
  EXPECT_EQ(text.planes(), 1);
  const auto* begin = text.data();
  const auto* end = begin + text.width() * text.height();
  EXPECT_TRUE(std::all_of(begin, end, [](std::uint8_t g) { return g == 0 || g == 255; }));
  EXPECT_GT(std::count(begin, end, 0), 1000);

  const Image<std::uint8_t> horse = read_gray(data_file("skimage/horse.png"));
  EXPECT_EQ(horse.width(), 400);
  EXPECT_EQ(horse.height(), 328);
  const cv::Mat original = cv::imread(data_file("skimage/horse.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(original.type(), CV_8UC4);
  EXPECT_EQ(horse.at(200, 164), original.at<cv::Vec4b>(164, 200)[0]);
}

TEST_F(IoTest, ReadGrayRejectsRealColour) {
  const std::string path = data_file("tum/TUM_color.png");
  expect_error([&] { read_gray(path); }, path, "colour image");
}

TEST_F(IoTest, ReadsPclGrabberTiffDepth) {
  // Kinect v1 depth in mm, 0 = no reading; the scene is 0.5-5 m away.
  const Image<std::uint16_t> depth = read_depth(data_file(grabber_frame + "_depth.tiff"));
  EXPECT_EQ(depth.width(), 640);
  EXPECT_EQ(depth.height(), 480);
  EXPECT_EQ(depth.planes(), 1);
  const std::uint16_t median = median_nonzero(depth);
  EXPECT_GT(median, 500);
  EXPECT_LT(median, 5000);
}

TEST_F(IoTest, ReadsPclGrabberTiffColour) {
  const std::string path = data_file(grabber_frame + "_rgb.tiff");
  const Image<std::uint8_t> rgb = read_color(path);
  EXPECT_EQ(rgb.width(), 640);
  EXPECT_EQ(rgb.height(), 480);
  ASSERT_EQ(rgb.planes(), 3);
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  int differences = 0;
  for (int y = 0; y < 480; y += 7) {
    for (int x = 0; x < 640; x += 7) {
      for (int c = 0; c < 3; ++c) differences += rgb.at(x, y, c) != bgr.at<cv::Vec3b>(y, x)[2 - c];
    }
  }
  EXPECT_EQ(differences, 0);
}

TEST_F(IoTest, ReadsClopemaDepthPngs) {
  // Garments on a table seen from about 1 m; most pixels have a reading.
  for (const char* name : {"clopema/cloD01158.png", "clopema/cloD00023.png"}) {
    const Image<std::uint16_t> depth = read_depth(data_file(name));
    EXPECT_EQ(depth.width(), 640) << name;
    EXPECT_EQ(depth.height(), 480) << name;
    const auto valid = std::count_if(depth.data(), depth.data() + depth.width() * depth.height(),
                                     [](std::uint16_t d) { return d != 0; });
    EXPECT_GT(valid, 640 * 480 / 2) << name;
    EXPECT_GT(median_nonzero(depth), 400) << name;
    EXPECT_LT(median_nonzero(depth), 2500) << name;
  }
}

TEST_F(IoTest, ReadsTumDepthAndColour) {
  // TUM depth is in 1/5000 m; an office desk lies 0.5-4 m away.
  const Image<std::uint16_t> depth = read_depth(data_file("tum/TUM_depth.png"));
  EXPECT_EQ(depth.width(), 640);
  EXPECT_EQ(depth.height(), 480);
  const double median_m = median_nonzero(depth) / 5000.0;
  EXPECT_GT(median_m, 0.5);
  EXPECT_LT(median_m, 4.0);

  const Image<std::uint8_t> color = read_color(data_file("tum/TUM_color.png"));
  EXPECT_EQ(color.width(), 640);
  EXPECT_EQ(color.height(), 480);
  ASSERT_EQ(color.planes(), 3);
  const cv::Mat bgr = cv::imread(data_file("tum/TUM_color.png"), cv::IMREAD_COLOR);
  EXPECT_EQ(color.at(100, 200, 0), bgr.at<cv::Vec3b>(200, 100)[2]);
  EXPECT_EQ(color.at(100, 200, 2), bgr.at<cv::Vec3b>(200, 100)[0]);
}

TEST_F(IoTest, ReadDepthRejectsWrongPixelFormats) {
  const std::string gray8 = temp("gray8.png");
  write_gray_png(gray8, random_image<std::uint8_t>(8, 8, 1, 5).view());
  expect_error([&] { read_depth(gray8); }, gray8, "16-bit");

  const std::string color = data_file("tum/TUM_color.png");
  expect_error([&] { read_depth(color); }, color, "1-channel");

  const std::string float_tiff = temp("float.tiff");
  ASSERT_TRUE(cv::imwrite(float_tiff, cv::Mat(4, 4, CV_32F, cv::Scalar(1.5))));
  expect_error([&] { read_depth(float_tiff); }, float_tiff, "32F");

  const std::string color16 = temp("color16.png");
  ASSERT_TRUE(cv::imwrite(color16, cv::Mat(4, 4, CV_16UC3, cv::Scalar(1, 2, 3))));
  expect_error([&] { read_depth(color16); }, color16, "3-channel");
}

TEST_F(IoTest, ReadColorRejectsGreyAlphaAndSixteenBit) {
  const std::string gray = temp("gray.png");
  write_gray_png(gray, random_image<std::uint8_t>(8, 8, 1, 6).view());
  expect_error([&] { read_color(gray); }, gray, "3-channel");

  const std::string rgba = data_file("skimage/horse.png");
  expect_error([&] { read_color(rgba); }, rgba, "4-channel");

  const std::string depth = data_file("clopema/cloD01158.png");
  expect_error([&] { read_color(depth); }, depth, "8-bit");
}

TEST_F(IoTest, UnreadableImageFilesAreRejected) {
  const std::string missing = temp("missing.png");
  expect_error([&] { read_depth(missing); }, missing, "no such file");
  expect_error([&] { read_color(missing); }, missing, "no such file");

  const std::string empty = temp("empty.png");
  write_bytes(empty, "");
  expect_error([&] { read_gray(empty); }, empty, "empty");

  const std::string garbage = temp("garbage.png");
  write_bytes(garbage, std::string(300, 'x'));
  expect_error([&] { read_depth(garbage); }, garbage, "not a PNG or TIFF");

  const std::string directory = temp("a_directory.png");
  fs::create_directory(directory);
  expect_error([&] { read_depth(directory); }, directory, "not a regular file");
}

TEST_F(IoTest, TruncatedPngIsRejectedAtEveryCut) {
  const std::string source = data_file("clopema/cloD01158.png");
  const std::size_t size = fs::file_size(source);
  for (const std::size_t length : {std::size_t{20}, size / 10, size / 2, size * 9 / 10, size - 12, size - 1}) {
    const std::string cut = truncated_copy(source, length, "cut_" + std::to_string(length) + ".png");
    expect_error([&] { read_depth(cut); }, cut, "truncated PNG");
  }
}

TEST_F(IoTest, CorruptPngDataIsRejected) {
  // The chunk structure is intact but the compressed pixels are not: libpng's CRC check must catch it.
  std::string bytes = read_bytes(data_file("clopema/cloD01158.png"));
  const std::size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  for (std::size_t i = idat + 100; i < idat + 200; ++i) bytes[i] = static_cast<char>(~bytes[i]);
  const std::string path = temp("corrupt.png");
  write_bytes(path, bytes);
  expect_error([&] { read_depth(path); }, path, "cannot be decoded");
}

TEST_F(IoTest, TruncatedTiffIsRejected) {
  const std::string source = data_file(grabber_frame + "_depth.tiff");
  const std::size_t size = fs::file_size(source);
  for (const std::size_t length : {std::size_t{8}, size / 2, size - 100}) {
    const std::string cut = truncated_copy(source, length, "cut_" + std::to_string(length) + ".tiff");
    expect_error([&] { read_depth(cut); }, cut, "cannot be decoded");
  }
}

TEST_F(IoTest, EmptyOrMisshapenImageWritesAreRejected) {
  const std::string path = temp("out.png");
  expect_error([&] { write_depth_png(path, Image<std::uint16_t>().view()); }, path, "empty 0x0");
  expect_error([&] { write_color_png(path, Image<std::uint8_t>().view()); }, path, "empty 0x0");
  expect_error([&] { write_gray_png(path, Image<std::uint8_t>(0, 0).view()); }, path, "empty 0x0");
  expect_error([&] { write_color_png(path, Image<std::uint8_t>(4, 4, 1).view()); }, path, "3 plane");
  expect_error([&] { write_depth_png(path, Image<std::uint16_t>(4, 4, 2).view()); }, path, "1 plane");
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(IoTest, WriteIntoMissingDirectoryFails) {
  const std::string path = temp("no/such/dir/depth.png");
  expect_error([&] { write_depth_png(path, Image<std::uint16_t>(4, 4).view()); }, path, "cannot be opened");
}

// ---- OpenCV conversions ---------------------------------------------------------------------------------

template <class T>
class CvConvertTest : public ::testing::Test {};
using CvPixelTypes = ::testing::Types<std::uint8_t, std::uint16_t, std::int32_t, float, double>;
TYPED_TEST_SUITE(CvConvertTest, CvPixelTypes);

TYPED_TEST(CvConvertTest, PlanesBecomeChannelsAndBack) {
  using T = TypeParam;
  Image<T> image(13, 7, 3);
  for (int p = 0; p < 3; ++p) {
    for (int y = 0; y < 7; ++y) {
      for (int x = 0; x < 13; ++x) image.at(x, y, p) = static_cast<T>(p * 50 + y * 13 + x);
    }
  }
  std::vector<cv::Mat> channels;
  for (int p = 0; p < 3; ++p) channels.push_back(to_cv_mat(image.view(), p));
  EXPECT_EQ(channels[1].type(), CV_MAKETYPE(cv::DataType<T>::depth, 1));
  EXPECT_EQ(channels[2].at<T>(6, 12), image.at(12, 6, 2));
  cv::Mat merged;
  cv::merge(channels, merged);
  EXPECT_EQ(from_cv_mat<T>(merged), image);
}

TEST(CvConvert, ToCvMatHonoursStridesAndCopies) {
  // A 3x2 window at (1, 1) of a 5x4 two-plane image: strides wider than the window.
  Image<float> image(5, 4, 2);
  for (int p = 0; p < 2; ++p) {
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 5; ++x) image.at(x, y, p) = static_cast<float>(p * 1000 + y * 10 + x);
    }
  }
  ImageView<float> window = image.view();
  window.data = &image.at(1, 1);
  window.width = 3;
  window.height = 2;
  const cv::Mat mat = to_cv_mat(window, 1);
  ASSERT_EQ(mat.rows, 2);
  ASSERT_EQ(mat.cols, 3);
  EXPECT_EQ(mat.at<float>(1, 2), 1000.0f + 2 * 10 + 3);
  image.at(1, 1, 1) = -1.0f;  // the Mat owns its pixels
  EXPECT_EQ(mat.at<float>(0, 0), 1000.0f + 10 + 1);
}

TEST(CvConvert, MismatchesAreErrors) {
  const cv::Mat bytes(3, 3, CV_8UC1, cv::Scalar(7));
  try {
    from_cv_mat<float>(bytes);
    ADD_FAILURE() << "a CV_8U Mat became a float image";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    EXPECT_NE(std::string(e.what()).find("CV_8UC1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(from_cv_mat<std::uint8_t>(cv::Mat()), Error);
  const int sizes[3] = {2, 2, 2};
  EXPECT_THROW(from_cv_mat<std::uint8_t>(cv::Mat(3, sizes, CV_8U)), Error);
  const Image<std::uint16_t> image(4, 4, 2);
  EXPECT_THROW(to_cv_mat(image.view(), 2), Error);
  EXPECT_THROW(to_cv_mat(image.view(), -1), Error);
  EXPECT_THROW(to_cv_mat(Image<std::uint16_t>().view(), 0), Error);
}

// ---- PCL conversions ------------------------------------------------------------------------------------

TEST(PclConvert, RoundTripKeepsOrganizationAndMissingPoints) {
  const OrganizedCloud cloud = random_cloud(21, 9, 7);
  const pcl::PointCloud<pcl::PointXYZ> points = to_pcl(cloud);
  EXPECT_EQ(points.width, 21u);
  EXPECT_EQ(points.height, 9u);
  EXPECT_TRUE(points.isOrganized());
  EXPECT_FALSE(points.is_dense);
  EXPECT_EQ(points.at(4, 3).z, cloud.z.at(4, 3));
  expect_same_cloud(cloud, from_pcl(points));
}

TEST(PclConvert, DenseCloudIsMarkedDense) {
  OrganizedCloud cloud(3, 2);
  for (int v = 0; v < 2; ++v) {
    for (int u = 0; u < 3; ++u) cloud.x.at(u, v) = cloud.y.at(u, v) = cloud.z.at(u, v) = 1.0f;
  }
  EXPECT_TRUE(to_pcl(cloud).is_dense);
}

TEST(PclConvert, UnorganizedCloudIsRejected) {
  pcl::PointCloud<pcl::PointXYZ> points(12, 1);
  try {
    from_pcl(points);
    ADD_FAILURE() << "an unorganized cloud was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unorganized"), std::string::npos) << e.what();
  }
}

TEST(PclConvert, PartlyFinitePointBecomesMissing) {
  pcl::PointCloud<pcl::PointXYZ> points(2, 2);
  for (auto& p : points.points) p = pcl::PointXYZ(1.0f, 2.0f, 3.0f);
  points.at(1, 0).x = std::numeric_limits<float>::quiet_NaN();
  const OrganizedCloud cloud = from_pcl(points);
  EXPECT_FALSE(cloud.valid(1, 0));
  EXPECT_TRUE(std::isnan(cloud.y.at(1, 0)));
  EXPECT_TRUE(cloud.valid(0, 1));
  EXPECT_EQ(cloud.z.at(0, 1), 3.0f);
}

// ---- PCD ------------------------------------------------------------------------------------------------

class PcdEncodingTest : public IoTest, public ::testing::WithParamInterface<PcdEncoding> {};

TEST_P(PcdEncodingTest, RoundTripIsBitExact) {
  const OrganizedCloud cloud = random_cloud(33, 17, 8);
  const std::string path = temp("cloud.pcd");
  write_pcd(path, cloud, GetParam());
  expect_same_cloud(cloud, read_pcd(path));
}

TEST_P(PcdEncodingTest, TruncatedFileIsRejected) {
  const std::string path = temp("cloud.pcd");
  write_pcd(path, random_cloud(33, 17, 9), GetParam());
  const std::string cut = truncated_copy(path, fs::file_size(path) * 2 / 3, "cut.pcd");
  expect_error([&] { read_pcd(cut); }, cut, "truncated");
}

std::string encoding_name(const ::testing::TestParamInfo<PcdEncoding>& param) {
  switch (param.param) {
    case PcdEncoding::ascii: return "ascii";
    case PcdEncoding::binary: return "binary";
    case PcdEncoding::binary_compressed: return "binary_compressed";
  }
  return "unknown";
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PcdEncodingTest,
                         ::testing::Values(PcdEncoding::ascii, PcdEncoding::binary, PcdEncoding::binary_compressed),
                         encoding_name);

TEST_F(IoTest, ReadsFivePeopleCloud) {
  // Kinect, people 2-4 m away: organized 640x480, most points valid, z within the sensor's range.
  const OrganizedCloud cloud = read_pcd(data_file("pcl/five_people.pcd"));
  ASSERT_EQ(cloud.width(), 640);
  ASSERT_EQ(cloud.height(), 480);
  EXPECT_GT(count_valid(cloud), 640 * 480 / 2);
  float min_z = std::numeric_limits<float>::infinity(), max_z = 0.0f;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (!cloud.valid(u, v)) continue;
      min_z = std::min(min_z, cloud.z.at(u, v));
      max_z = std::max(max_z, cloud.z.at(u, v));
    }
  }
  EXPECT_GT(min_z, 0.3f);
  EXPECT_LT(max_z, 10.0f);
}

TEST_F(IoTest, BackprojectedTiffDepthMatchesPclGrabberCloud) {
  // PCL's own cloud of this frame is the ground truth for depth -> cloud (z = d/1000, x = (u - 320) z / 525).
  const Image<std::uint16_t> depth = read_depth(data_file(grabber_frame + "_depth.tiff"));
  const OrganizedCloud ours = backproject(depth.view(), CameraIntrinsics{525, 525, 320, 240, 640, 480}, 0.001);
  const OrganizedCloud pcl_cloud = read_pcd(data_file(grabber_frame + ".pcd"));
  ASSERT_EQ(pcl_cloud.width(), 640);
  ASSERT_EQ(pcl_cloud.height(), 480);
  int mask_mismatches = 0, value_mismatches = 0;
  double worst = 0.0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (ours.valid(u, v) != pcl_cloud.valid(u, v)) {
        ++mask_mismatches;
        continue;
      }
      if (!ours.valid(u, v)) continue;
      const double dx = std::abs(ours.x.at(u, v) - pcl_cloud.x.at(u, v));
      const double dy = std::abs(ours.y.at(u, v) - pcl_cloud.y.at(u, v));
      const double dz = std::abs(ours.z.at(u, v) - pcl_cloud.z.at(u, v));
      const double delta = std::max({dx, dy, dz});
      worst = std::max(worst, delta);
      value_mismatches += delta > 1e-6;
    }
  }
  EXPECT_EQ(mask_mismatches, 0);
  EXPECT_EQ(value_mismatches, 0) << "worst |delta| " << worst << " m";
  std::ostringstream worst_text;
  worst_text << std::scientific << worst;
  RecordProperty("worst_delta_m", worst_text.str());
  EXPECT_GT(count_valid(ours), 640 * 480 / 2);
}

TEST_F(IoTest, TruncatedRealPcdIsRejected) {
  const std::string source = data_file(grabber_frame + ".pcd");
  const std::string bytes = read_bytes(source);
  const std::size_t header = bytes.find("DATA binary_compressed\n") + 23;
  // PCL pads the file with zeros after the LZF stream; the last byte that matters ends the stream.
  std::uint32_t compressed = 0;
  std::memcpy(&compressed, &bytes[header], 4);
  const std::size_t stream_end = header + 8 + compressed;
  ASSERT_LE(stream_end, bytes.size());
  for (const std::size_t length : {header, header + 4, bytes.size() / 2, stream_end - 1}) {
    const std::string cut = truncated_copy(source, length, "cut_" + std::to_string(length) + ".pcd");
    expect_error([&] { read_pcd(cut); }, cut, "truncated PCD");
  }
}

TEST_F(IoTest, CorruptPcdHeadersAreRejected) {
  // Each of these crashes or hangs PCL's own reader (garbage, empty, a bogus uncompressed size) or makes it
  // print an error and return a negative code.
  const std::string real = read_bytes(data_file(grabber_frame + ".pcd"));
  const std::size_t data_at = real.find("DATA binary_compressed\n") + 23;
  const auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string bytes = real;
    bytes.replace(bytes.find(from), from.size(), to);
    const std::string path = temp(name);
    write_bytes(path, bytes);
    return path;
  };
  const std::string garbage = temp("garbage.pcd");
  write_bytes(garbage, std::string("\x00\x13garbage", 9) + std::string(500, '\x7f'));
  expect_error([&] { read_pcd(garbage); }, garbage, "no DATA line");

  const std::string empty = temp("empty.pcd");
  write_bytes(empty, "");
  expect_error([&] { read_pcd(empty); }, empty, "is empty");

  const std::string text = temp("text.pcd");
  write_bytes(text, "hello\nworld\n");
  expect_error([&] { read_pcd(text); }, text, "corrupt PCD header");

  const std::string bad_width = variant("bad_width.pcd", "WIDTH 640", "WIDTH 64x");
  expect_error([&] { read_pcd(bad_width); }, bad_width, "WIDTH '64x'");

  const std::string bad_points = variant("bad_points.pcd", "POINTS 307200", "POINTS 307201");
  expect_error([&] { read_pcd(bad_points); }, bad_points, "POINTS 307201");

  const std::string bad_size = variant("bad_size.pcd", "SIZE 4 4 4 4", "SIZE 4 4 4");
  expect_error([&] { read_pcd(bad_size); }, bad_size, "different numbers of fields");

  const std::string no_z = variant("no_z.pcd", "FIELDS x y z rgba", "FIELDS x y q rgba");
  expect_error([&] { read_pcd(no_z); }, no_z, "no z field");

  const std::string int_x = variant("int_x.pcd", "TYPE F F F U", "TYPE U F F U");
  expect_error([&] { read_pcd(int_x); }, int_x, "field x");

  std::string bytes = real;
  const std::uint32_t bogus = 0xfffffff0u;
  std::memcpy(&bytes[data_at + 4], &bogus, 4);  // the uncompressed size
  const std::string bad_unpacked = temp("bad_unpacked.pcd");
  write_bytes(bad_unpacked, bytes);
  expect_error([&] { read_pcd(bad_unpacked); }, bad_unpacked, "unpacks to");

  bytes = real;
  std::fill(bytes.begin() + static_cast<std::ptrdiff_t>(data_at) + 8,
            bytes.begin() + static_cast<std::ptrdiff_t>(data_at) + 2000, '\xff');  // the LZF stream
  const std::string bad_lzf = temp("bad_lzf.pcd");
  write_bytes(bad_lzf, bytes);
  expect_error([&] { read_pcd(bad_lzf); }, bad_lzf, "PCL cannot read it");
}

TEST_F(IoTest, UnorganizedPcdIsRejected) {
  pcl::PointCloud<pcl::PointXYZ> points(10, 1);
  for (auto& p : points.points) p = pcl::PointXYZ(1.0f, 2.0f, 3.0f);
  const std::string path = temp("unorganized.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, points), 0);
  expect_error([&] { read_pcd(path); }, path, "unorganized cloud (HEIGHT 1, WIDTH 10)");
}

TEST_F(IoTest, AsciiPcdWithoutXyzOrWithBadValuesIsRejected) {
  const std::string header_xy =
      "VERSION 0.7\nFIELDS x y intensity\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n";
  const std::string no_xyz = temp("no_xyz.pcd");
  write_bytes(no_xyz, header_xy + "1 2 3\n1 2 3\n1 2 3\n1 2 3\n");
  expect_error([&] { read_pcd(no_xyz); }, no_xyz, "no z field");

  const std::string header_xyz =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n";
  const std::string good = temp("good.pcd");
  write_bytes(good, header_xyz + "1 2 3\nnan nan nan\n4 5 6\n7 8 9\n");
  const OrganizedCloud cloud = read_pcd(good);
  EXPECT_EQ(cloud.width(), 2);
  EXPECT_FALSE(cloud.valid(1, 0));
  EXPECT_EQ(cloud.z.at(1, 1), 9.0f);

  const std::string short_file = temp("short.pcd");
  write_bytes(short_file, header_xyz + "1 2 3\n4 5 6\n");
  expect_error([&] { read_pcd(short_file); }, short_file, "PCL cannot read it");
}

TEST_F(IoTest, MissingPcdAndEmptyCloudWrite) {
  const std::string missing = temp("missing.pcd");
  expect_error([&] { read_pcd(missing); }, missing, "no such file");
  const std::string out = temp("empty.pcd");
  expect_error([&] { write_pcd(out, OrganizedCloud(0, 0), PcdEncoding::binary); }, out, "empty 0x0");
  const std::string nowhere = temp("no/such/dir/cloud.pcd");
  expect_error([&] { write_pcd(nowhere, random_cloud(3, 3, 1), PcdEncoding::binary_compressed); }, nowhere,
               "PCL cannot write it");
}

// ---- meshes ---------------------------------------------------------------------------------------------

// Two triangles sharing an edge, with one unused vertex so the round trip keeps vertices no face uses.
TriangleMesh sample_mesh(bool with_uv) {
  TriangleMesh mesh;
  mesh.vertices = {
      {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.1f}, {1.0f, 1.0f, -0.25f}, {0.0f, 1.0f, 1e-7f}, {3.0f, 3.0f, 3.0f}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  if (with_uv) mesh.uv = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 0.333333343f}, {0.5f, 0.5f}};
  return mesh;
}

void expect_same_mesh(const TriangleMesh& expected, const TriangleMesh& actual) {
  EXPECT_EQ(actual.vertices, expected.vertices);
  EXPECT_EQ(actual.triangles, expected.triangles);
  EXPECT_EQ(actual.uv, expected.uv);
}

TEST_F(IoTest, PlyAndObjRoundTripsAreExact) {
  for (const bool with_uv : {false, true}) {
    const TriangleMesh mesh = sample_mesh(with_uv);
    const std::string ply = temp("mesh.ply");
    const std::string obj = temp("mesh.obj");
    write_ply(ply, mesh);
    write_obj(obj, mesh);
    EXPECT_NE(read_bytes(ply).find("format binary_little_endian 1.0"), std::string::npos);
    expect_same_mesh(mesh, read_mesh(ply));
    expect_same_mesh(mesh, read_mesh(obj));
  }
}

TEST_F(IoTest, ReadMeshDispatchesOnExtensionCaseInsensitively) {
  const std::string upper = temp("MESH.PLY");
  write_ply(upper, sample_mesh(false));
  EXPECT_EQ(read_mesh(upper).triangles.size(), 2u);
  const std::string other = temp("mesh.stl");
  write_bytes(other, "solid x\n");
  expect_error([&] { read_mesh(other); }, other, "unknown mesh extension");
  const std::string missing = temp("missing.obj");
  expect_error([&] { read_mesh(missing); }, missing, "no such file");
}

TEST_F(IoTest, AsciiPlyWithQuadsAndTexcoords) {
  // A non-convex (dart) quad 0-1-2-3 whose reflex corner is 1: only diagonal 1-3 lies inside it.
  const std::string path = temp("quads.ply");
  write_bytes(path,
              "ply\nformat ascii 1.0\ncomment a dart\nelement vertex 4\nproperty float x\nproperty float y\n"
              "property float z\nproperty float s\nproperty float t\nproperty uchar red\nelement face 1\n"
              "property list uchar int vertex_indices\nend_header\n"
              "0 0 0 0 0 255\n1 0.2 0 0.5 0 255\n2 0 0 1 0 255\n1 2 0 0.5 1 255\n4 0 1 2 3\n");
  const TriangleMesh mesh = read_mesh(path);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.uv.size(), 4u);
  EXPECT_EQ(mesh.uv[3], Eigen::Vector2f(0.5f, 1.0f));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[0], Eigen::Vector3i(0, 1, 3));
  EXPECT_EQ(mesh.triangles[1], Eigen::Vector3i(1, 2, 3));
}

TEST_F(IoTest, ObjQuadsNegativeIndicesAndSharedVertexWithTwoUvs) {
  const std::string path = temp("quads.obj");
  write_bytes(path,
              "# a square and a triangle; vertex 1 is used with two different vt\nmtllib none.mtl\no square\n"
              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\nvn 0 0 1\n"
              "usemtl cloth\ns off\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4/-1 -3/2 -1/4\n");
  const TriangleMesh mesh = read_mesh(path);
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Eigen::Vector3i(0, 2, 3));
  ASSERT_EQ(mesh.vertices.size(), 5u);  // vertex 1 duplicated for vt 5
  EXPECT_EQ(mesh.triangles[2], Eigen::Vector3i(4, 1, 3));
  EXPECT_EQ(mesh.vertices[4], mesh.vertices[0]);
  EXPECT_EQ(mesh.uv[4], Eigen::Vector2f(0.5f, 0.5f));
  EXPECT_EQ(mesh.uv[0], Eigen::Vector2f(0.0f, 0.0f));
}

TEST_F(IoTest, CorruptPlyFilesAreRejected) {
  const std::string good = temp("good.ply");
  write_ply(good, sample_mesh(true));
  const std::string good_bytes = read_bytes(good);
  const std::size_t header_end = good_bytes.find("end_header\n") + 11;

  for (const std::size_t length : {header_end - 5, header_end + 10, good_bytes.size() - 1}) {
    const std::string cut = truncated_copy(good, length, "cut_" + std::to_string(length) + ".ply");
    expect_error([&] { read_mesh(cut); }, cut, "truncated");
  }

  const std::string longer = temp("longer.ply");
  write_bytes(longer, good_bytes + "xx");
  expect_error([&] { read_mesh(longer); }, longer, "2 bytes follow");

  std::string bytes = good_bytes;
  const std::int32_t bad_index = 17;
  std::memcpy(&bytes[bytes.size() - 4], &bad_index, 4);  // last corner of the last face
  const std::string out_of_range = temp("out_of_range.ply");
  write_bytes(out_of_range, bytes);
  expect_error([&] { read_mesh(out_of_range); }, out_of_range, "face 1: vertex index 17 is out of range");

  const std::string garbage = temp("garbage.ply");
  write_bytes(garbage, std::string(200, '\x01'));
  expect_error([&] { read_mesh(garbage); }, garbage, "not a PLY file");

  const std::string big_endian = temp("big_endian.ply");
  write_bytes(big_endian, "ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n");
  expect_error([&] { read_mesh(big_endian); }, big_endian, "binary_big_endian");

  const std::string ascii_head =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0\n";
  const std::string pentagon = temp("pentagon.ply");
  write_bytes(pentagon, ascii_head + "5 0 1 2 3 4\n");
  expect_error([&] { read_mesh(pentagon); }, pentagon, "5 corners");

  const std::string word = temp("word.ply");
  write_bytes(word, ascii_head + "3 0 one 2\n");
  expect_error([&] { read_mesh(word); }, word, "'one' is not a number");

  const std::string ascii_short = temp("ascii_short.ply");
  write_bytes(ascii_short, ascii_head + "3 0 1\n");
  expect_error([&] { read_mesh(ascii_short); }, ascii_short, "face 0: the file ends early");

  const std::string ascii_negative = temp("ascii_negative.ply");
  write_bytes(ascii_negative, ascii_head + "3 0 -1 2\n");
  expect_error([&] { read_mesh(ascii_negative); }, ascii_negative, "vertex index -1 is out of range");

  const std::string no_z = temp("no_z.ply");
  write_bytes(no_z, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n");
  expect_error([&] { read_mesh(no_z); }, no_z, "lacks x, y or z");

  const std::string nan_vertex = temp("nan_vertex.ply");
  write_bytes(nan_vertex,
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n0 nan 0\n");
  expect_error([&] { read_mesh(nan_vertex); }, nan_vertex, "vertex 0 is not finite", ErrorCode::invalid_argument);
}

TEST_F(IoTest, CorruptObjFilesAreRejected) {
  const auto obj = [&](const std::string& name, const std::string& text) {
    const std::string path = temp(name);
    write_bytes(path, text);
    return path;
  };
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

  const std::string out_of_range = obj("out_of_range.obj", vertices + "f 1 2 7\n");
  expect_error([&] { read_mesh(out_of_range); }, out_of_range, "line 4: vertex index 7 is out of range");

  const std::string zero = obj("zero.obj", vertices + "f 0 1 2\n");
  expect_error([&] { read_mesh(zero); }, zero, "vertex index 0 is out of range");

  const std::string too_negative = obj("too_negative.obj", vertices + "f -4 1 2\n");
  expect_error([&] { read_mesh(too_negative); }, too_negative, "vertex index -4");

  const std::string bad_vt = obj("bad_vt.obj", vertices + "vt 0 0\nf 1/1 2/2 3/1\n");
  expect_error([&] { read_mesh(bad_vt); }, bad_vt, "texture coordinate index 2");

  const std::string mixed = obj("mixed.obj", vertices + "vt 0 0\nf 1/1 2/1 3/1\nf 1 2 3\n");
  expect_error([&] { read_mesh(mixed); }, mixed, "mix corners with and without");

  const std::string word = obj("word.obj", "v 0 zero 0\n");
  expect_error([&] { read_mesh(word); }, word, "'zero' is not a number");

  const std::string short_v = obj("short_v.obj", "v 0 0\n");
  expect_error([&] { read_mesh(short_v); }, short_v, "v needs 3");

  const std::string pentagon = obj("pentagon.obj", vertices + "v 1 1 0\nv 2 2 0\nf 1 2 3 4 5\n");
  expect_error([&] { read_mesh(pentagon); }, pentagon, "5 corners");

  const std::string garbage = obj("garbage.obj", std::string("\x89\x01\x02 binary \xff\n") + vertices);
  expect_error([&] { read_mesh(garbage); }, garbage, "unknown statement");

  const std::string free_form = obj("free_form.obj", vertices + "cstype bspline\ncurv 0 1 1 2\n");
  expect_error([&] { read_mesh(free_form); }, free_form, "free-form geometry");

  const std::string empty = obj("empty.obj", "# nothing\n");
  expect_error([&] { read_mesh(empty); }, empty, "no vertices");
}

TEST_F(IoTest, InvalidMeshWritesAreRejected) {
  TriangleMesh bad_index = sample_mesh(false);
  bad_index.triangles.push_back({0, 1, 9});
  const std::string ply = temp("bad.ply");
  expect_error([&] { write_ply(ply, bad_index); }, ply, "triangle 2", ErrorCode::invalid_argument);
  TriangleMesh not_finite = sample_mesh(false);
  not_finite.vertices[1].x() = std::numeric_limits<float>::infinity();
  const std::string obj = temp("bad.obj");
  expect_error([&] { write_obj(obj, not_finite); }, obj, "vertex 1 is not finite", ErrorCode::invalid_argument);
  expect_error([&] { write_obj(obj, TriangleMesh{}); }, obj, "no vertices");
  EXPECT_FALSE(fs::exists(ply));
  EXPECT_FALSE(fs::exists(obj));
}

// ---- robustness ------------------------------------------------------------------------------------------

// Seeded random damage (cuts, flipped bytes, mostly in the header) to one good file of each format: each
// read must either succeed or throw weft::Error naming the file, never crash or throw anything else.
TEST_F(IoTest, RandomDamageGivesOnlyWeftErrors) {
  const std::string png = temp("good.png");
  write_depth_png(png, random_image<std::uint16_t>(24, 16, 1, 10).view());
  const std::string ply = temp("good.ply");
  write_ply(ply, sample_mesh(true));
  const std::string obj = temp("good.obj");
  write_obj(obj, sample_mesh(true));
  const std::string pcd_ascii = temp("good_ascii.pcd");
  write_pcd(pcd_ascii, random_cloud(8, 6, 11), PcdEncoding::ascii);
  const std::string pcd_binary = temp("good_binary.pcd");
  write_pcd(pcd_binary, random_cloud(8, 6, 12), PcdEncoding::binary);
  const std::string pcd_compressed = temp("good_compressed.pcd");
  write_pcd(pcd_compressed, random_cloud(8, 6, 13), PcdEncoding::binary_compressed);

  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> cases = {
      {png, [](const std::string& p) { read_depth(p); }},
      {ply, [](const std::string& p) { read_mesh(p); }},
      {obj, [](const std::string& p) { read_mesh(p); }},
      {pcd_ascii, [](const std::string& p) { read_pcd(p); }},
      {pcd_binary, [](const std::string& p) { read_pcd(p); }},
      {pcd_compressed, [](const std::string& p) { read_pcd(p); }}};
  std::mt19937 rng(2024);
  int rejected = 0, attempts = 0;
  for (const auto& [good, read] : cases) {
    const std::string original = read_bytes(good);
    const std::string damaged = temp("damaged" + fs::path(good).extension().string());
    for (int trial = 0; trial < 150; ++trial) {
      std::string bytes = original;
      const int kind = trial % 3;
      if (kind == 0) bytes.resize(std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng));
      const std::size_t reach = kind == 1 ? std::min<std::size_t>(bytes.size(), 300) : bytes.size();
      for (int flips = 0; kind != 0 && flips < 1 + trial % 4; ++flips) {
        bytes[std::uniform_int_distribution<std::size_t>(0, reach - 1)(rng)] ^= static_cast<char>(1 + rng() % 255);
      }
      write_bytes(damaged, bytes);
      ++attempts;
      try {
        read(damaged);
      } catch (const Error& e) {
        ++rejected;
        EXPECT_NE(std::string(e.what()).find(damaged), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GT(rejected, attempts / 2);  // most damage is detectable; flipped bits in float data are not
}

}  // namespace
}  // namespace weft::io
