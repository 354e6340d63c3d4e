// PNG/TIFF images through OpenCV: sniff the container, check it is whole, decode, then insist on the exact
// pixel format asked for, since imdecode happily returns whatever the file happens to hold.
#include "weft/io/image_io.hpp"

#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string_view>
#include <vector>

#include "file_bytes.hpp"
#include "png_structure.hpp"
#include "weft/io/opencv_convert.hpp"

namespace weft::io {
namespace {

bool has_tiff_signature(std::string_view bytes) {
  return bytes.substr(0, 4) == std::string_view("II*\0", 4) || bytes.substr(0, 4) == std::string_view("MM\0*", 4);
}

// "16-bit, 3-channel": how an error says what the file holds.
std::string describe_pixels(const cv::Mat& mat) {
  std::string depth = cv::depthToString(mat.depth());
  return depth + ", " + std::to_string(mat.channels()) + "-channel";
}

// Decodes a PNG or TIFF file as stored (IMREAD_UNCHANGED: no conversion of depth or channels).
cv::Mat decode_image(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  if (bytes.empty()) throw file_error(path, "is empty");
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw file_error(path, "is over 2 GiB, more than OpenCV's decoder takes");
  }
  if (has_png_signature(bytes)) {
    check_png_structure(bytes, path);
  } else if (!has_tiff_signature(bytes)) {
    throw file_error(path, "not a PNG or TIFF file");
  }
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  cv::Mat image;
  try {
    image = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw file_error(path, std::string("cannot be decoded: ") + e.what());
  }
  if (image.empty()) throw file_error(path, "cannot be decoded (corrupt or truncated image data)");
  return image;
}

// Encodes as PNG in memory, so the file is a PNG whatever extension the path has, then writes it.
void encode_png(const std::string& path, const cv::Mat& image) {
  std::vector<uchar> encoded;
  bool ok = false;
  try {
    ok = cv::imencode(".png", image, encoded);
  } catch (const cv::Exception& e) {
    throw file_error(path, std::string("PNG encoding failed: ") + e.what());
  }
  if (!ok) throw file_error(path, "PNG encoding failed");
  write_file_bytes(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

template <class T>
void require_writable_image(const std::string& path, ConstImageView<T> image, int planes, const char* kind) {
  if (image.empty()) throw file_error(path, std::string("cannot write an empty ") + describe_size(image) + " " + kind);
  if (image.planes != planes) {
    throw file_error(path, std::string("a ") + kind + " image needs " + std::to_string(planes) + " plane(s), got " +
                               describe_size(image));
  }
}

// cv::split gives B, G, R; weft stores R, G, B.
Image<std::uint8_t> rgb_planes_from_bgr(const cv::Mat& bgr) {
  std::vector<cv::Mat> channels;
  cv::split(bgr, channels);
  Image<std::uint8_t> rgb(bgr.cols, bgr.rows, 3);
  for (int c = 0; c < 3; ++c) {
    const Image<std::uint8_t> plane = from_cv_mat<std::uint8_t>(channels[2 - c]);
    std::copy(plane.data(), plane.data() + plane.width() * plane.height(), &rgb.at(0, 0, c));
  }
  return rgb;
}

}  // namespace

Image<std::uint16_t> read_depth(const std::string& path) {
  const cv::Mat image = decode_image(path);
  if (image.depth() != CV_16U || image.channels() != 1) {
    throw file_error(path, "a depth image must be 16-bit unsigned, 1-channel; the file is " + describe_pixels(image));
  }
  return from_cv_mat<std::uint16_t>(image);
}

void write_depth_png(const std::string& path, ConstImageView<std::uint16_t> depth) {
  require_writable_image(path, depth, 1, "depth");
  encode_png(path, to_cv_mat(depth, 0));
}

Image<std::uint8_t> read_color(const std::string& path) {
  const cv::Mat image = decode_image(path);
  if (image.depth() != CV_8U || image.channels() != 3) {
    throw file_error(path, "a colour image must be 8-bit, 3-channel (RGB); the file is " + describe_pixels(image));
  }
  return rgb_planes_from_bgr(image);
}

void write_color_png(const std::string& path, ConstImageView<std::uint8_t> rgb) {
  require_writable_image(path, rgb, 3, "colour");
  const std::vector<cv::Mat> bgr = {to_cv_mat(rgb, 2), to_cv_mat(rgb, 1), to_cv_mat(rgb, 0)};
  cv::Mat interleaved;
  cv::merge(bgr, interleaved);
  encode_png(path, interleaved);
}

Image<std::uint8_t> read_gray(const std::string& path) {
  const cv::Mat image = decode_image(path);
  const int channels = image.channels();
  if (image.depth() != CV_8U || (channels != 1 && channels != 3 && channels != 4)) {
    throw file_error(path, "a grey image must be 8-bit with 1, 3 or 4 channels; the file is " + describe_pixels(image));
  }
  if (channels == 1) return from_cv_mat<std::uint8_t>(image);
  std::vector<cv::Mat> planes;
  cv::split(image, planes);
  const int coloured = cv::countNonZero(planes[0] != planes[1]) + cv::countNonZero(planes[1] != planes[2]);
  if (coloured > 0) {
    throw file_error(path, "is a colour image (R, G, B differ at some pixels); a grey image needs R = G = B");
  }
  return from_cv_mat<std::uint8_t>(planes[0]);
}

void write_gray_png(const std::string& path, ConstImageView<std::uint8_t> gray) {
  require_writable_image(path, gray, 1, "grey");
  encode_png(path, to_cv_mat(gray, 0));
}

}  // namespace weft::io
