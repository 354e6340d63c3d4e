// The simd Active Random Forest schedule: dense mode shares tiles of rows among threads, each tile walks
// one tree after another a vector of pixels at a time; view mode is the reference walk.
#include "arf_simd.hpp"

#include <algorithm>
#include <string>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

ArfKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::arf_kernels, avx2::arf_kernels, avx512::arf_kernels);
}

// Rows per tile, the unit of work between threads. Within a tile every tree is walked by all its pixels
// before the next (tree-major, arf_simd_kernels.hpp); 8 rows of a 320-wide view are 2560 pixels, enough
// walks to amortize loading a ≈ 90-kB tree into L2, and 240 rows make 30 tiles for 2 threads.
constexpr int tile_rows = 8;

}  // namespace

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads) {
  const ArfKernels k = kernels_for_this_cpu();
  const ArfDenseRow row{view.data, view.width, view.height, static_cast<std::int32_t>(view.row_stride),
                        static_cast<std::int32_t>(view.plane_stride)};
  const int tiles = (view.height + tile_rows - 1) / tile_rows;
  const int used = std::max(1, std::min(threads, tiles));
#pragma omp parallel for num_threads(used) if (used > 1) schedule(dynamic, 1)
  for (int tile = 0; tile < tiles; ++tile) {
    const int y0 = tile * tile_rows, y1 = std::min(view.height, y0 + tile_rows);
    for (int t = 0; t < forest.trees(); ++t) {
      k.dense_tile(forest.nodes.data(), forest.tree_first[t], row, y0, y1, leaves.row(0, t), leaves.row_stride);
    }
  }
}

void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached) {
  reference::arf_traverse_views(forest, views, reached);
}

}  // namespace weft::simd
