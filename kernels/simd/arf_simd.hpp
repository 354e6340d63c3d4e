// simd backend of Active Random Forest traversal: dense mode tree-major, each tree repacked into 32-byte
// nodes and walked by every valid pixel of a background-padded copy of the view, a vector of lanes at a
// time that are refilled with the next pixel as each reaches its leaf; view mode the scalar walk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "simd_target.hpp"
#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"
#include "weft/reference/arf.hpp"

namespace weft::simd {

// A split node as the dense kernel fetches it: 8 four-byte fields, two to a 64-bit gather. `word` packs
// what a step needs beside the offsets and threshold: test (bits 0-1), channel (bit 2), whether the left
// and right children are leaves (bits 3, 4), so a leaf is never fetched, and the left child's index
// within the tree (bits 5-31; arf::validate bounds a tree's size so it fits).
struct ArfPackedNode {
  float u[6];
  float threshold;
  std::int32_t word;
};
static_assert(sizeof(ArfPackedNode) == 32, "two nodes to a cache line, four 64-bit gathers a node");
inline constexpr int arf_word_channel_shift = 2;
inline constexpr int arf_word_left_leaf_shift = 3;
inline constexpr int arf_word_right_leaf_shift = 4;
inline constexpr int arf_word_left_shift = 5;

// The view as the dense kernel reads it, and the pixels it walks.
//
// Channel c is the (width + 2) × (height + 2) plane at padded + c · padded_plane with a one-pixel border,
// NaNs replaced by the channel's background and the border holding it too: a probe clamped to
// [−1, width] × [−1, height] then reads exactly the reference's value (arf.hpp's border rule) with no
// test in the walk. Pixel k of the walk (k < count, the valid pixels in raster order) is at (x[k], y[k])
// with 1 / depth inverse_depth[k] and its result at leaves + out_offset[k] in each tree's plane; every
// array has `lane_padding` readable entries past count, so a vector load never reads out of bounds.
struct ArfDensePlan {
  const float* padded;
  std::int32_t padded_row;
  std::int32_t padded_plane;
  int width;
  int height;
  const float* x;
  const float* y;
  const float* inverse_depth;
  const std::int32_t* out_offset;
  int count;
};
inline constexpr int arf_lane_padding = 64;

struct ArfKernels {
  // Pixels [begin, end) of the plan walk the packed tree whose root (a split node) is nodes[0]; pixel k's
  // leaf, as the global index tree_first + its index in the tree, goes to leaves[out_offset[k]].
  void (*dense_tree)(const ArfPackedNode* nodes, std::int32_t tree_first, const ArfDensePlan& plan, int begin, int end,
                     std::int32_t* leaves);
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

// The backend entries: the function of weft/kernels/arf.hpp; (tree, pixel chunk) pairs shared among up to
// `threads` threads (each pixel's result is computed alone, so how they are shared cannot change it).
void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads);
// View mode is about trees × depth ≈ 2000 node steps: one thread, the reference walk (vectors of trees
// would need a gather per lane from a different view, for microseconds).
void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached);

}  // namespace weft::simd
