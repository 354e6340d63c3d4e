// simd backend of Active Random Forest traversal: dense mode a vector of pixels per tree step (node
// fields and probes fetched with gathers), view mode the scalar walk compiled per target.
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
  // Row y of every tree in [first_tree, last_tree): leaves[t] points at plane t's row y.
  void (*dense_row)(const arf::Node* nodes, const std::int32_t* roots, int first_tree, int last_tree,
                    const ArfDenseRow& view, int y, std::int32_t* const* leaves);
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

// The backend entries: the function of weft/kernels/arf.hpp; rows shared among up to `threads` threads
// (each pixel's result is computed alone, so how rows are shared cannot change it).
void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads);
// View mode is about trees × depth ≈ 2000 node steps: one thread, the reference walk (vectors of trees
// would need a gather per lane from a different view, for microseconds).
void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached);

}  // namespace weft::simd
