// IDSC histograms over inner distances and inner angles (idsc.hpp).
#include "weft/engine/spreading/idsc.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// The inner angle at i towards j, in [0, 2π).
double inner_angle(const Contour2& c, const InnerDistances& d, int i, int j) {
  const int n = d.points;
  const Eigen::Vector2d tangent =
      c[static_cast<std::size_t>((i + 1) % n)] - c[static_cast<std::size_t>((i + n - 1) % n)];
  const Eigen::Vector2d towards = c[static_cast<std::size_t>(d.step(i, j))] - c[static_cast<std::size_t>(i)];
  const double a = std::atan2(tangent.x() * towards.y() - tangent.y() * towards.x(), tangent.dot(towards));
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

double mean_inner_distance(const InnerDistances& d) {
  double sum = 0;
  long count = 0;
  for (int i = 0; i < d.points; ++i) {
    for (int j = 0; j < d.points; ++j) {
      if (i != j && std::isfinite(d.at(i, j))) sum += d.at(i, j), ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace

IdscDescriptors idsc(const Contour2& contour, const IdscParams& params) {
  require(params.distance_bins >= 1 && params.angle_bins >= 1 && params.inner_radius > 0 &&
              params.outer_radius > params.inner_radius,
          ErrorCode::invalid_argument, "IDSC: needs at least one bin each way and 0 < inner radius < outer radius");
  const InnerDistances d = inner_distances(contour, params.inner);
  const double mean = mean_inner_distance(d);
  require(mean > 0, ErrorCode::invalid_argument, "IDSC: the contour's points all coincide");
  const double log_inner = std::log(params.inner_radius), log_span = std::log(params.outer_radius) - log_inner;
  IdscDescriptors out;
  out.points = d.points;
  out.bins = params.distance_bins * params.angle_bins;
  out.histograms.assign(static_cast<std::size_t>(out.points) * out.bins, 0.0f);
  for (int i = 0; i < d.points; ++i) {
    float* h = &out.histograms[static_cast<std::size_t>(i) * out.bins];
    int counted = 0;
    for (int j = 0; j < d.points; ++j) {
      if (j == i || !std::isfinite(d.at(i, j))) continue;
      const double r =
          (std::log(std::max(d.at(i, j), 1e-9 * mean) / mean) - log_inner) / log_span * params.distance_bins;
      const int rb = std::clamp(static_cast<int>(std::floor(r)), 0, params.distance_bins - 1);
      // Angle bins centred on the tangent: points along a straight stretch of contour lie at exactly 0 or π,
      // which must not sit on a bin edge where rounding would toss them between two bins.
      const double turns = inner_angle(contour, d, i, j) / (2 * std::numbers::pi) * params.angle_bins + 0.5;
      const int ab = static_cast<int>(std::floor(turns)) % params.angle_bins;
      h[rb * params.angle_bins + ab] += 1.0f;
      ++counted;
    }
    for (int b = 0; b < out.bins && counted > 0; ++b) h[b] /= static_cast<float>(counted);
  }
  return out;
}

double chi_square(const float* a, const float* b, int bins) {
  double sum = 0;
  for (int k = 0; k < bins; ++k) {
    const double s = static_cast<double>(a[k]) + b[k];
    if (s > 0) sum += (static_cast<double>(a[k]) - b[k]) * (static_cast<double>(a[k]) - b[k]) / s;
  }
  return 0.5 * sum;
}

}  // namespace weft::engine
