// Parameters of surface normal estimation (weft::normals): shared by the reference and the fast backends,
// so they live with the core types. The function itself is stated in weft/kernels/normals.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace weft::normals {

enum class Method { covariance, average_3d_gradient };

// Defaults are PCL's IntegralImageNormalEstimation defaults: smoothing 10, max depth change factor 0.02.
struct NormalParams {
  Method method = Method::covariance;
  float normal_smoothing_size = 10.0f;     // the largest window SIDE in pixels (PCL semantics); > 2, finite
  float max_depth_change_factor = 0.02f;   // relative depth jump that makes an edge; > 0, finite
  bool depth_dependent_smoothing = false;  // allow windows up to normal_smoothing_size + z/10 (z in metres)
};

inline constexpr int normal_planes = 4;  // output planes: nx, ny, nz, curvature

// Chamfer distances to a depth jump are kept in integer tenths of a pixel: PCL's weights 1 and 1.4.
inline constexpr std::int32_t chamfer_axis_step = 10;
inline constexpr std::int32_t chamfer_diagonal_step = 14;

// PCL's window rule: the side of the smoothing window at pixel (u, v) of a w×h cloud with depth z and
// distance `distance_tenths` to the nearest depth jump, or 0 where the pixel gets no normal. Every backend
// uses this one definition, so validity masks agree exactly.
inline std::int32_t window_side(float z, std::int32_t distance_tenths, const NormalParams& params, int u, int v, int w,
                                int h) {
  if (!std::isfinite(z)) return 0;
  const float cap =
      params.depth_dependent_smoothing ? params.normal_smoothing_size + z / 10.0f : params.normal_smoothing_size;
  if (distance_tenths <= 2 * chamfer_axis_step || !(cap > 2.0f)) return 0;
  const auto cap_side = static_cast<std::int32_t>(std::floor(std::min(cap, static_cast<float>(w + h))));
  const std::int32_t side = std::min(distance_tenths / chamfer_axis_step, cap_side);
  const int margin = params.method == Method::average_3d_gradient ? 1 : 0;
  const int u0 = u - side / 2;
  const int v0 = v - side / 2;
  const bool fits = u0 >= margin && v0 >= margin && u0 + side <= w - margin && v0 + side <= h - margin;
  return fits ? side : 0;
}

}  // namespace weft::normals
