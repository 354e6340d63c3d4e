// Deep-copying conversions between weft images and cv::Mat, for the peer tests and OpenCV-based tools.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <type_traits>

#include "weft/core/image.hpp"

namespace weft::io {

// T is one of std::uint8_t, std::uint16_t, std::int32_t, float, double (CV_8U, CV_16U, CV_32S, CV_32F, CV_64F).

// One plane of `view` as a single-channel Mat of T's depth; the Mat owns its pixels, so it outlives the view.
// An empty view or a plane outside 0..planes-1 is an Error.
template <class T>
cv::Mat to_cv_mat(ConstImageView<T> view, int plane = 0);

// The same for a mutable view (template deduction does not see ImageView's conversion to a const view).
template <class T>
requires(!std::is_const_v<T>) cv::Mat to_cv_mat(ImageView<T> view, int plane = 0) {
  return to_cv_mat<T>(ConstImageView<T>(view), plane);
}

// A 2-D Mat of T's depth as an Image whose planes are the Mat's channels (a BGR Mat gives planes B, G, R).
// A Mat of another depth, an empty Mat or one with more than two dimensions is an Error.
template <class T>
Image<T> from_cv_mat(const cv::Mat& mat);

}  // namespace weft::io
