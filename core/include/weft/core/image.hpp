// Strided, multi-plane image views and the owning Image that backs them.
//
// Planes are stored one after another (planar, not interleaved): FINDDD's 13 or 41 vote planes and the
// integral images of each are separate planes, and a kernel can stream one plane at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "weft/core/error.hpp"

namespace weft {

// A non-owning window onto pixels. Strides are in elements, not bytes, and are never negative.
template <class T>
struct ImageView {
  T* data = nullptr;
  int width = 0;
  int height = 0;
  int planes = 1;
  std::ptrdiff_t row_stride = 0;    // elements from one row to the next
  std::ptrdiff_t plane_stride = 0;  // elements from one plane to the next

  T* row(int y, int plane = 0) const { return data + plane * plane_stride + y * row_stride; }
  T& at(int x, int y, int plane = 0) const { return row(y, plane)[x]; }
  bool empty() const { return width <= 0 || height <= 0 || planes <= 0 || data == nullptr; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }

  operator ImageView<const T>() const  // NOLINT: a mutable view is usable wherever a const one is
      requires(!std::is_const_v<T>) {
    return {data, width, height, planes, row_stride, plane_stride};
  }
};

template <class T>
using ConstImageView = ImageView<const T>;

// An owning image with tightly packed rows and planes.
template <class T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, int planes = 1, T fill = T{}) : width_(width), height_(height), planes_(planes) {
    require(width >= 0 && height >= 0 && planes >= 1, ErrorCode::invalid_argument,
            "image size " + std::to_string(width) + "x" + std::to_string(height) + " with " + std::to_string(planes) +
                " planes");
    pixels_.assign(static_cast<std::size_t>(width) * height * planes, fill);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int planes() const { return planes_; }
  bool empty() const { return pixels_.empty(); }
  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  T& at(int x, int y, int plane = 0) { return view().at(x, y, plane); }
  const T& at(int x, int y, int plane = 0) const { return view().at(x, y, plane); }

  ImageView<T> view() { return {pixels_.data(), width_, height_, planes_, width_, plane_stride()}; }
  ConstImageView<T> view() const { return {pixels_.data(), width_, height_, planes_, width_, plane_stride()}; }

  friend bool operator==(const Image&, const Image&) = default;

 private:
  std::ptrdiff_t plane_stride() const { return static_cast<std::ptrdiff_t>(width_) * height_; }

  std::vector<T> pixels_;
  int width_ = 0;
  int height_ = 0;
  int planes_ = 1;
};

// "640x480x13" — used in every size error message.
template <class T>
std::string describe_size(const ImageView<T>& view) {
  return std::to_string(view.width) + "x" + std::to_string(view.height) + "x" + std::to_string(view.planes);
}

}  // namespace weft
