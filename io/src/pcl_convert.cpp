// OrganizedCloud (three planes) <-> pcl::PointCloud<PointXYZ> (row-major array of points).
#include "weft/io/pcl_convert.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace weft::io {

pcl::PointCloud<pcl::PointXYZ> to_pcl(const OrganizedCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZ> out(static_cast<std::uint32_t>(cloud.width()),
                                     static_cast<std::uint32_t>(cloud.height()));
  bool dense = true;
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      pcl::PointXYZ& p = out.at(u, v);
      p.x = cloud.x.at(u, v);
      p.y = cloud.y.at(u, v);
      p.z = cloud.z.at(u, v);
      dense = dense && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }
  }
  out.is_dense = dense;
  return out;
}

OrganizedCloud from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  require(cloud.height > 1, ErrorCode::invalid_argument,
          "from_pcl: unorganized cloud (height " + std::to_string(cloud.height) + ", width " +
              std::to_string(cloud.width) + "); weft needs an organized cloud");
  require(cloud.points.size() == static_cast<std::size_t>(cloud.width) * cloud.height, ErrorCode::size_mismatch,
          "from_pcl: " + std::to_string(cloud.points.size()) + " points for width " + std::to_string(cloud.width) +
              " x height " + std::to_string(cloud.height));
  require(cloud.width <= static_cast<std::uint32_t>(std::numeric_limits<int>::max()) &&
              cloud.height <= static_cast<std::uint32_t>(std::numeric_limits<int>::max()),
          ErrorCode::invalid_argument, "from_pcl: cloud too large");
  OrganizedCloud out(static_cast<int>(cloud.width), static_cast<int>(cloud.height));
  for (int v = 0; v < out.height(); ++v) {
    for (int u = 0; u < out.width(); ++u) {
      const pcl::PointXYZ& p = cloud.at(u, v);
      // A partly finite point is no point: OrganizedCloud marks missing points with NaN in all three.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      out.x.at(u, v) = p.x;
      out.y.at(u, v) = p.y;
      out.z.at(u, v) = p.z;
    }
  }
  return out;
}

}  // namespace weft::io
