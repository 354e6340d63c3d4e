// Algorithm 2's sliding deformation window (deformation_windows.hpp).
#include "weft/engine/spreading/deformation_windows.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/error.hpp"

namespace weft::engine {

Deformation largest_deformation(const Contour2& garment, const Contour2& aligned, const DeformationParams& params) {
  const int n = static_cast<int>(garment.size());
  require(aligned.size() == garment.size(), ErrorCode::invalid_argument,
          "deformation: C_g and C_s need one point each");
  require(params.window > 0 && params.window % 2 == 1 && n >= params.window, ErrorCode::invalid_argument,
          "deformation: the window must be odd, positive and no longer than the contour");
  require(params.threshold_m >= 0, ErrorCode::invalid_argument, "deformation: the threshold must be ≥ 0");
  std::vector<Eigen::Vector2d> vectors(garment.size());
  Deformation d;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d tangent =
        garment[static_cast<std::size_t>((i + 1) % n)] - garment[static_cast<std::size_t>((i + n - 1) % n)];
    const Eigen::Vector2d outward(tangent.y(), -tangent.x());  // of a counter-clockwise contour
    const Eigen::Vector2d v = aligned[static_cast<std::size_t>(i)] - garment[static_cast<std::size_t>(i)];
    vectors[static_cast<std::size_t>(i)] = v.dot(outward) > 0 ? v : Eigen::Vector2d::Zero();
    d.max_distance_m = std::max(d.max_distance_m, vectors[static_cast<std::size_t>(i)].norm());
  }
  d.found = d.max_distance_m > params.threshold_m;
  if (!d.found) return d;
  const int half = params.window / 2;
  double best = -1;
  for (int c = 0; c < n; ++c) {
    double squares = 0;
    for (int k = -half; k <= half; ++k) squares += vectors[static_cast<std::size_t>((c + k + n) % n)].squaredNorm();
    if (squares > best) best = squares, d.centre = c;
  }
  d.window_norm_m = std::sqrt(best);
  for (int k = -half; k <= half; ++k) {
    const std::size_t i = static_cast<std::size_t>((d.centre + k + n) % n);
    d.centroid += garment[i] / params.window;
    d.mean_vector += vectors[i] / params.window;
  }
  return d;
}

}  // namespace weft::engine
