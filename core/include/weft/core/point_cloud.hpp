// Organized point clouds: one point per pixel, stored as three planes (structure of arrays).
#pragma once

#include <cmath>
#include <cstddef>

#include "weft/core/image.hpp"

namespace weft {

// x, y, z in metres in the camera frame (x right, y down, z forward). A missing point has NaN in all three.
struct OrganizedCloud {
  Image<float> x;
  Image<float> y;
  Image<float> z;

  OrganizedCloud() = default;
  OrganizedCloud(int width, int height);

  int width() const { return z.width(); }
  int height() const { return z.height(); }
  std::size_t size() const { return static_cast<std::size_t>(width()) * height(); }
  bool valid(int u, int v) const { return std::isfinite(z.at(u, v)); }
};

}  // namespace weft
