// simd backend of normal-based edge detection: the five steps of normal_edges.hpp as four row passes over
// NaN-padded float planes, each pixel's float operations exactly those of the reference, vectorized along
// the row and shared among threads by rows.
#pragma once

#include <cstddef>
#include <cstdint>

#include "simd_target.hpp"
#include "weft/core/image.hpp"

namespace weft::simd {

// The padded planes: row pointers address pixel (0, y); at least `normal_edges_pad` floats of NaN lie left
// and right of every row and max(r, 1) NaN rows above and below, so every neighbour read is in bounds and a
// pixel outside the image reads as invalid. Kernels process whole vectors, up to `columns` (the width
// rounded up to a multiple of the widest vector), writing NaN past the image width.
inline constexpr int normal_edges_pad = 32;
inline constexpr int normal_edges_vector_floats = 16;

struct NormalEdgeKernels {
  // Step 1 for `width` pixels of one row: `frame` is row y of frame 0, frame i lies i·plane_stride later.
  void (*temporal_row)(const float* frame, std::ptrdiff_t plane_stride, int frames, int width, float* out);
  // Step 2: `t` is row y of the padded temporal plane.
  void (*spatial_row)(const float* t, std::ptrdiff_t stride, int radius, int columns, float* out);
  // Steps 3 and 4: `s` is row v of the padded spatial plane; camera constants as normal_edges::FloatCamera.
  void (*normal_row)(const float* s, std::ptrdiff_t stride, int v, int columns, const float* camera, float* nx,
                     float* ny, float* nz);
  // Step 5: rows v of the padded normal planes; writes 0 / 255 for `columns` pixels.
  void (*edge_row)(const float* nx, const float* ny, const float* nz, std::ptrdiff_t stride, int columns,
                   float threshold, std::uint8_t* out);
};

namespace sse4_2 {
NormalEdgeKernels normal_edges_kernels();
}
namespace avx2 {
NormalEdgeKernels normal_edges_kernels();
}
namespace avx512 {
NormalEdgeKernels normal_edges_kernels();
}

// The backend entry; camera = {cx, cy, 1/fx, 1/fy} as floats.
void normal_edges(ConstImageView<float> frames, const float (&camera)[4], int spatial_radius, float threshold,
                  ImageView<std::uint8_t> edges, int threads);

}  // namespace weft::simd
