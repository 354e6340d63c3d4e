// weft planar images <-> cv::Mat (interleaved channels), always by copy so neither side aliases the other.
#include "weft/io/opencv_convert.hpp"

#include <algorithm>
#include <opencv2/core.hpp>
#include <string>

namespace weft::io {
namespace {

template <class T>
constexpr int cv_depth_of() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return CV_8U;
  if constexpr (std::is_same_v<T, std::uint16_t>) return CV_16U;
  if constexpr (std::is_same_v<T, std::int32_t>) return CV_32S;
  if constexpr (std::is_same_v<T, float>) return CV_32F;
  if constexpr (std::is_same_v<T, double>) return CV_64F;
}

}  // namespace

template <class T>
cv::Mat to_cv_mat(ConstImageView<T> view, int plane) {
  require(!view.empty(), ErrorCode::invalid_argument, "to_cv_mat: empty image " + describe_size(view));
  require(plane >= 0 && plane < view.planes, ErrorCode::invalid_argument,
          "to_cv_mat: plane " + std::to_string(plane) + " of a " + describe_size(view) + " image");
  cv::Mat mat(view.height, view.width, CV_MAKETYPE(cv_depth_of<T>(), 1));
  for (int y = 0; y < view.height; ++y) {
    const T* row = view.row(y, plane);
    std::copy(row, row + view.width, mat.ptr<T>(y));
  }
  return mat;
}

template <class T>
Image<T> from_cv_mat(const cv::Mat& mat) {
  require(!mat.empty(), ErrorCode::invalid_argument, "from_cv_mat: empty Mat");
  require(mat.dims == 2, ErrorCode::invalid_argument,
          "from_cv_mat: Mat has " + std::to_string(mat.dims) + " dimensions, images have 2");
  require(mat.depth() == cv_depth_of<T>(), ErrorCode::invalid_argument,
          "from_cv_mat: Mat is " + cv::typeToString(mat.type()) + ", the image's pixels are " +
              cv::depthToString(cv_depth_of<T>()));
  const int channels = mat.channels();
  Image<T> image(mat.cols, mat.rows, channels);
  for (int y = 0; y < mat.rows; ++y) {
    const T* row = mat.ptr<T>(y);
    for (int x = 0; x < mat.cols; ++x) {
      for (int c = 0; c < channels; ++c) image.at(x, y, c) = row[x * channels + c];
    }
  }
  return image;
}

#define WEFT_IO_INSTANTIATE_CV(T)                        \
  template cv::Mat to_cv_mat<T>(ConstImageView<T>, int); \
  template Image<T> from_cv_mat<T>(const cv::Mat&);
WEFT_IO_INSTANTIATE_CV(std::uint8_t)
WEFT_IO_INSTANTIATE_CV(std::uint16_t)
WEFT_IO_INSTANTIATE_CV(std::int32_t)
WEFT_IO_INSTANTIATE_CV(float)
WEFT_IO_INSTANTIATE_CV(double)
#undef WEFT_IO_INSTANTIATE_CV

}  // namespace weft::io
