// Non-maxima suppression across the fold and pruning to sparse candidates (see the header).
#include "weft/kernels/ridge_points.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "weft/core/error.hpp"
#include "weft/kernels/ridge.hpp"

namespace weft::ridge {
namespace {

constexpr float tan_22_5 = 0.41421356f;

struct Step {
  int dx, dy;
};

// The 8-neighbour step nearest to the direction n (n and −n give the same line, so 4 steps suffice).
Step nearest_step(float nx, float ny) {
  const float ax = std::fabs(nx), ay = std::fabs(ny);
  if (ay <= tan_22_5 * ax) return {1, 0};
  if (ax <= tan_22_5 * ay) return {0, 1};
  return {1, (nx > 0) == (ny > 0) ? 1 : -1};
}

float response_or_zero(ConstImageView<float> maps, int x, int y) {
  if (x < 0 || y < 0 || x >= maps.width || y >= maps.height) return 0.0f;
  return maps.at(x, y, response_plane);
}

void require_maps(ConstImageView<float> maps) {
  require(!maps.empty() && maps.planes == plane_count, ErrorCode::size_mismatch,
          "ridge maps must have " + std::to_string(plane_count) + " planes, not " + describe_size(maps));
}

RidgePoint point_at(ConstImageView<float> maps, int x, int y) {
  return {x,
          y,
          maps.at(x, y, response_plane),
          maps.at(x, y, sigma_plane),
          maps.at(x, y, normal_x_plane),
          maps.at(x, y, normal_y_plane)};
}

bool similar(const RidgePoint& a, const RidgePoint& b, const PruneParams& p, float min_cos) {
  const float ratio = std::max(a.sigma, b.sigma) / std::min(a.sigma, b.sigma);
  const float cos_angle = std::fabs(a.normal_x * b.normal_x + a.normal_y * b.normal_y);
  return ratio <= p.max_scale_ratio && cos_angle >= min_cos;
}

}  // namespace

Image<std::uint8_t> suppress_non_maxima(ConstImageView<float> maps, float min_response) {
  require_maps(maps);
  require(min_response >= 0, ErrorCode::invalid_argument,
          "ridge min_response " + std::to_string(min_response) + " must be a non-negative height");
  Image<std::uint8_t> ridges(maps.width, maps.height);
  for (int y = 0; y < maps.height; ++y) {
    for (int x = 0; x < maps.width; ++x) {
      const float r = maps.at(x, y, response_plane);
      if (!(r > min_response)) continue;
      const Step s = nearest_step(maps.at(x, y, normal_x_plane), maps.at(x, y, normal_y_plane));
      if (r > response_or_zero(maps, x - s.dx, y - s.dy) && r >= response_or_zero(maps, x + s.dx, y + s.dy)) {
        ridges.at(x, y) = ridge_value;
      }
    }
  }
  return ridges;
}

std::vector<RidgePoint> prune(ConstImageView<float> maps, ConstImageView<std::uint8_t> ridges,
                              const PruneParams& params) {
  require_maps(maps);
  require(ridges.width == maps.width && ridges.height == maps.height && ridges.planes == 1, ErrorCode::size_mismatch,
          "ridge skeleton " + describe_size(ridges) + " does not match the " + describe_size(maps) + " maps");
  require(params.radius_sigmas >= 0 && params.max_scale_ratio >= 1 && params.max_angle_deg >= 0 &&
              params.max_angle_deg <= 90,
          ErrorCode::invalid_argument, "ridge pruning needs radius ≥ 0, scale ratio ≥ 1 and an angle in [0, 90]");
  std::vector<RidgePoint> candidates;
  Image<std::int32_t> index(maps.width, maps.height, 1, -1);
  for (int y = 0; y < maps.height; ++y) {
    for (int x = 0; x < maps.width; ++x) {
      if (ridges.at(x, y) == 0 || !(maps.at(x, y, response_plane) > 0)) continue;
      candidates.push_back(point_at(maps, x, y));
    }
  }
  // Strongest first; equal responses in raster order (stable sort of a raster-ordered list).
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const RidgePoint& a, const RidgePoint& b) { return a.response > b.response; });
  for (std::size_t i = 0; i < candidates.size(); ++i) index.at(candidates[i].x, candidates[i].y) = static_cast<int>(i);

  const float min_cos = static_cast<float>(std::cos(params.max_angle_deg * std::numbers::pi / 180.0));
  std::vector<std::uint8_t> deleted(candidates.size(), 0);
  std::vector<RidgePoint> kept;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (deleted[i]) continue;
    const RidgePoint& p = candidates[i];
    kept.push_back(p);
    const float radius = params.radius_sigmas * p.sigma;
    const int reach = static_cast<int>(std::floor(radius));
    for (int y = std::max(0, p.y - reach); y <= std::min(maps.height - 1, p.y + reach); ++y) {
      for (int x = std::max(0, p.x - reach); x <= std::min(maps.width - 1, p.x + reach); ++x) {
        const int j = index.at(x, y);
        if (j <= static_cast<int>(i) || deleted[j]) continue;
        const float dx = static_cast<float>(x - p.x), dy = static_cast<float>(y - p.y);
        if (dx * dx + dy * dy <= radius * radius && similar(p, candidates[j], params, min_cos)) deleted[j] = 1;
      }
    }
  }
  return kept;
}

}  // namespace weft::ridge
