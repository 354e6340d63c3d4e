// The simd Active Random Forest schedule: dense mode shares rows among threads, each row walks every tree
// a vector of pixels at a time; view mode is the reference walk.
#include "arf_simd.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

ArfKernels kernels_for_this_cpu() {
  SimdTarget target{};
  std::string_view why;
  require(active_target(target, &why), ErrorCode::backend_unavailable, std::string(why));
  switch (target) {
    case SimdTarget::sse4_2: return sse4_2::arf_kernels();
    case SimdTarget::avx2: return avx2::arf_kernels();
    case SimdTarget::avx512: return avx512::arf_kernels();
  }
  throw Error(ErrorCode::backend_unavailable, "unknown SIMD target");
}

// Trees walked per pass over a row. One: a 100-tree, depth-20 forest is ≈ 9 MB, a tree ≈ 90 kB, so one
// tree and the 600 kB view can stay in L2 while a row's vectors walk it.
// Rows are the unit of work between threads; a 320×240 view has 240 of them for 2 threads.
constexpr int trees_per_block = 1;

}  // namespace

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads) {
  const ArfKernels k = kernels_for_this_cpu();
  const ArfDenseRow row{view.data, view.width, view.height, static_cast<std::int32_t>(view.row_stride),
                        static_cast<std::int32_t>(view.plane_stride)};
  const int trees = forest.trees();
  const int used = std::max(1, std::min(threads, view.height));
#pragma omp parallel num_threads(used) if (used > 1)
  {
    std::vector<std::int32_t*> rows(static_cast<std::size_t>(trees));
#pragma omp for schedule(dynamic, 4)
    for (int y = 0; y < view.height; ++y) {
      for (int t = 0; t < trees; ++t) rows[t] = leaves.row(y, t);
      for (int first = 0; first < trees; first += trees_per_block) {
        k.dense_row(forest.nodes.data(), forest.tree_first.data(), first, std::min(trees, first + trees_per_block),
                    row, y, rows.data());
      }
    }
  }
}

void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached) {
  reference::arf_traverse_views(forest, views, reached);
}

}  // namespace weft::simd
