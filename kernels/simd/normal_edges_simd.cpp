// The simd schedule of normal-based edge detection: four row passes (temporal, spatial, normals, edges) into
// NaN-padded planes, rows shared among threads. Every pixel's value depends only on the previous pass, so
// neither thread count nor row order changes a bit.
#include "normal_edges_simd.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

NormalEdgeKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::normal_edges_kernels, avx2::normal_edges_kernels, avx512::normal_edges_kernels);
}

// Fewer rows than this per thread and waking a thread costs more than the rows (a 640-px row of the four
// passes is a few microseconds).
constexpr int min_rows_per_thread = 32;

// A float plane with NaN padding (normal_edges_simd.hpp); row(y) addresses pixel (0, y).
class PaddedPlane {
 public:
  PaddedPlane(int columns, int height, int pad_rows)
      : stride_(columns + 2 * normal_edges_pad),
        pad_rows_(pad_rows),
        v_(static_cast<std::size_t>(stride_) * (height + 2 * pad_rows), std::numeric_limits<float>::quiet_NaN()) {}
  float* row(int y) { return v_.data() + (y + pad_rows_) * stride_ + normal_edges_pad; }
  std::ptrdiff_t stride() const { return stride_; }

 private:
  std::ptrdiff_t stride_;
  std::ptrdiff_t pad_rows_;
  std::vector<float> v_;
};

}  // namespace

void normal_edges(ConstImageView<float> frames, const float (&camera)[4], int spatial_radius, float threshold,
                  ImageView<std::uint8_t> edges, int threads) {
  const NormalEdgeKernels k = kernels_for_this_cpu();
  const int width = frames.width, height = frames.height;
  const int columns =
      (width + normal_edges_vector_floats - 1) / normal_edges_vector_floats * normal_edges_vector_floats;
  const int pad_rows = std::max(spatial_radius, 1);
  const int used = std::max(1, std::min(threads, height / min_rows_per_thread));
  PaddedPlane t(columns, height, pad_rows), s(columns, height, pad_rows);
  PaddedPlane nx(columns, height, 1), ny(columns, height, 1), nz(columns, height, 1);
#pragma omp parallel num_threads(used) if (used > 1)
  {
    std::vector<std::uint8_t> edge_row(static_cast<std::size_t>(columns));
#pragma omp for schedule(static)
    for (int y = 0; y < height; ++y) k.temporal_row(frames.row(y), frames.plane_stride, frames.planes, width, t.row(y));
#pragma omp for schedule(static)
    for (int y = 0; y < height; ++y) k.spatial_row(t.row(y), t.stride(), spatial_radius, columns, s.row(y));
#pragma omp for schedule(static)
    for (int y = 0; y < height; ++y)
      k.normal_row(s.row(y), s.stride(), y, columns, camera, nx.row(y), ny.row(y), nz.row(y));
#pragma omp for schedule(static)
    for (int y = 0; y < height; ++y) {
      k.edge_row(nx.row(y), ny.row(y), nz.row(y), nx.stride(), columns, threshold, edge_row.data());
      std::memcpy(edges.row(y), edge_row.data(), static_cast<std::size_t>(width));
    }
  }
}

}  // namespace weft::simd
