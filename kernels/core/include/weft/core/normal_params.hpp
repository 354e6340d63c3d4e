// Parameters of surface normal estimation (weft::normals): shared by the reference and the fast backends,
// so they live with the core types. The function itself is stated in weft/kernels/normals.hpp.
#pragma once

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

}  // namespace weft::normals
