// A new organized cloud starts with every point missing.
#include "weft/core/point_cloud.hpp"

#include <limits>

namespace weft {

OrganizedCloud::OrganizedCloud(int width, int height)
    : x(width, height, 1, std::numeric_limits<float>::quiet_NaN()),
      y(width, height, 1, std::numeric_limits<float>::quiet_NaN()),
      z(width, height, 1, std::numeric_limits<float>::quiet_NaN()) {}

}  // namespace weft
