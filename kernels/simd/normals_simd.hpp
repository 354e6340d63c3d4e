// simd backend of surface normals: per-target row kernels over a band's integral tables, and the
// multi-threaded band schedule around them (normals_simd.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd_target.hpp"
#include "weft/core/image.hpp"
#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::simd {

// One output row of a band. The tables are weft::integral tables ((W+1) columns) of the band's float planes:
// covariance: d_x, d_y, d_z and the split products (../src/normals_frame.hpp) of d = (p − band reference)·2^−k;
// average_3d_gradient: the halved central differences along x (3 planes), then along y (3 planes).
struct NormalRowJob {
  const double* table = nullptr;    // plane 0, table row 0
  std::ptrdiff_t row_stride = 0;    // table elements per row
  std::ptrdiff_t plane_stride = 0;  // table elements per plane
  int first_row = 0;                // the image row whose top edge is table row 0
  int v = 0;                        // the image row computed
  int width = 0;
  const std::int32_t* sides = nullptr;  // this row's window sides (0: no normal)
  const float* x = nullptr;             // this row's points, for the flip towards the camera
  const float* y = nullptr;
  const float* z = nullptr;
  float* out[4] = {};  // this row of the nx, ny, nz and curvature planes
};

struct NormalRowKernels {
  void (*covariance_row)(const NormalRowJob& job);
  void (*gradient_row)(const NormalRowJob& job);
};

namespace sse4_2 {
NormalRowKernels normal_row_kernels();
}
namespace avx2 {
NormalRowKernels normal_row_kernels();
}
namespace avx512 {
NormalRowKernels normal_row_kernels();
}

// Window sides, steps 1–3 of weft/kernels/normals.hpp, equal to weft::reference::normal_window_sides; rows
// are spread over up to `threads` threads.
Image<std::int32_t> normal_window_sides(const OrganizedCloud& cloud, const normals::NormalParams& params, int threads);

// The backend entry; the dispatcher has validated everything. The result does not depend on `threads`.
void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out, int threads);

}  // namespace weft::simd
