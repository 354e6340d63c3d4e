// simd backend of Active Random Forest traversal: dense mode tree-major over tiles of rows, a vector of
// pixels per tree step (node fields and probes fetched with gathers), view mode the scalar walk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "simd_target.hpp"
#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"
#include "weft/reference/arf.hpp"

namespace weft::simd {

// The view as the dense kernel addresses it: element (x, y) of plane c is
// data[c · plane_stride + y · row_stride + x], every index below 2³¹ (checked by the dispatcher).
struct ArfDenseRow {
  const float* data;
  int width;
  int height;
  std::int32_t row_stride;
  std::int32_t plane_stride;
};

struct ArfKernels {
  // Rows [y0, y1) of the tree rooted at `root`: row y of its leaf plane at leaves + y · leaves_row_stride.
  void (*dense_tile)(const arf::Node* nodes, std::int32_t root, const ArfDenseRow& view, int y0, int y1,
                     std::int32_t* leaves, std::ptrdiff_t leaves_row_stride);
};

namespace sse4_2 {
ArfKernels arf_kernels();
}
namespace avx2 {
ArfKernels arf_kernels();
}
namespace avx512 {
ArfKernels arf_kernels();
}

// The backend entries: the function of weft/kernels/arf.hpp; tiles of rows shared among up to `threads`
// threads (each pixel's result is computed alone, so how tiles are shared cannot change it).
void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads);
// View mode is about trees × depth ≈ 2000 node steps: one thread, the reference walk (vectors of trees
// would need a gather per lane from a different view, for microseconds).
void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached);

}  // namespace weft::simd
