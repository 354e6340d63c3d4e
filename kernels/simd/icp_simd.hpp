// simd backend of ICP's correspondence step: the eight-corner search of a batch of vertices at once,
// corners fetched with vector gathers, vertices shared among threads.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "simd_target.hpp"
#include "weft/core/distance_field.hpp"
#include "weft/core/rigid_transform.hpp"

namespace weft::simd {

// What the kernels read: the grid and the three closest-point planes, the transform as 12 floats.
struct IcpFieldView {
  float origin[3];
  float spacing;
  float inverse_spacing;
  float min_normal_squared;
  int nx, ny, nz;
  const float* closest_x;
  const float* closest_y;
  const float* closest_z;
};

struct IcpKernels {
  // Vertices [first, first + count) of `source` (x, y, z interleaved), under rotation r (row-major 3×3)
  // and translation t: the function of kernels/include/weft/kernels/icp.hpp, written to grid_point[j],
  // closest[3j..3j+2] and distance[j].
  void (*correspond)(const IcpFieldView& field, const float* source, const float* r, const float* t, int first,
                     int count, std::int32_t* grid_point, float* closest, float* distance);
};

// One definition per target, in icp_simd_kernels.hpp.
namespace sse4_2 {
IcpKernels icp_kernels();
}
namespace avx2 {
IcpKernels icp_kernels();
}
namespace avx512 {
IcpKernels icp_kernels();
}

// The backend entry: vertices shared among up to `threads` threads (each writes only its own vertices).
void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m, int threads);

}  // namespace weft::simd
