// Point-to-polygon distance (polygon_distance.hpp).
#include "weft/engine/boundary/polygon_distance.hpp"

#include <algorithm>
#include <cmath>

namespace weft::boundary {

double distance_to_polygon(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d a = polygon[i], ab = polygon[(i + 1) % polygon.size()] - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

}  // namespace weft::boundary
