// The simd Active Random Forest schedule: dense mode pads the view and lists its valid pixels once, then
// shares (tree, pixel chunk) pairs among threads, each repacking its tree and walking the chunk's pixels
// down it (arf_simd_kernels.hpp); view mode is the reference walk.
#include "arf_simd.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

ArfKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::arf_kernels, avx2::arf_kernels, avx512::arf_kernels);
}

float background(int channel) {
  return channel == static_cast<int>(arf::Channel::depth) ? arf::background_depth_m : arf::background_curvature;
}

// The storage behind an ArfDensePlan, and the result offsets of the pixels that walk no tree.
struct DensePlanStorage {
  std::vector<float> padded;
  std::vector<float> x, y, inverse_depth;
  std::vector<std::int32_t> out_offset;
  std::vector<std::int32_t> invalid_offset;
  ArfDensePlan plan{};
};

void pad_channels(ConstImageView<float> view, DensePlanStorage& s) {
  const std::size_t row = static_cast<std::size_t>(view.width) + 2, plane = row * (view.height + 2);
  s.padded.assign(plane * arf::channel_count, 0.0f);
  for (int c = 0; c < arf::channel_count; ++c) {
    float* out = s.padded.data() + c * plane;
    std::fill(out, out + plane, background(c));
    for (int y = 0; y < view.height; ++y) {
      const float* in = view.row(y, c);
      float* out_row = out + (y + 1) * row + 1;
      for (int x = 0; x < view.width; ++x) out_row[x] = std::isnan(in[x]) ? background(c) : in[x];
    }
  }
}

// The reference's sample rule: a pixel walks the trees where its depth d is finite and > 0, with 1 / d.
void list_pixels(ConstImageView<float> view, std::ptrdiff_t leaves_row_stride, DensePlanStorage& s) {
  for (int y = 0; y < view.height; ++y) {
    const float* depth = view.row(y, static_cast<int>(arf::Channel::depth));
    for (int x = 0; x < view.width; ++x) {
      const auto offset = static_cast<std::int32_t>(y * leaves_row_stride + x);
      if (!(std::isfinite(depth[x]) && depth[x] > 0.0f)) {
        s.invalid_offset.push_back(offset);
        continue;
      }
      s.x.push_back(static_cast<float>(x));
      s.y.push_back(static_cast<float>(y));
      s.inverse_depth.push_back(1.0f / depth[x]);
      s.out_offset.push_back(offset);
    }
  }
  const std::size_t padded_count = s.x.size() + arf_lane_padding;
  s.x.resize(padded_count, 0.0f);
  s.y.resize(padded_count, 0.0f);
  s.inverse_depth.resize(padded_count, 0.0f);
  s.out_offset.resize(padded_count, 0);
}

DensePlanStorage plan_dense(ConstImageView<float> view, std::ptrdiff_t leaves_row_stride) {
  DensePlanStorage s;
  pad_channels(view, s);
  list_pixels(view, leaves_row_stride, s);
  const auto row = static_cast<std::int32_t>(view.width + 2);
  s.plan = {s.padded.data(),
            row,
            row * (view.height + 2),
            view.width,
            view.height,
            s.x.data(),
            s.y.data(),
            s.inverse_depth.data(),
            s.out_offset.data(),
            static_cast<int>(s.x.size()) - arf_lane_padding};
  return s;
}

// Tree t in the kernel's layout: node indices within the tree, leaves marked in their parent's word.
void pack_tree(const arf::Forest& forest, int t, std::vector<ArfPackedNode>& out) {
  const std::int32_t first = forest.tree_first[t], end = forest.tree_first[t + 1];
  out.assign(static_cast<std::size_t>(end - first), ArfPackedNode{});
  for (std::int32_t i = first; i < end; ++i) {
    const arf::Node& n = forest.nodes[i];
    if (n.is_leaf()) continue;
    ArfPackedNode& p = out[static_cast<std::size_t>(i - first)];
    std::copy(std::begin(n.u), std::end(n.u), p.u);
    p.threshold = n.threshold;
    p.word = static_cast<std::int32_t>(n.test) | (n.channel << arf_word_channel_shift) |
             (forest.nodes[n.left].is_leaf() << arf_word_left_leaf_shift) |
             (forest.nodes[n.left + 1].is_leaf() << arf_word_right_leaf_shift) |
             ((n.left - first) << arf_word_left_shift);
  }
}

// Pixels per unit of work between threads: a tree's walk of the whole view when there are enough trees
// to share (2 threads, 100 trees), else pieces of it so that every thread gets work; each unit repacks
// its tree (≈ 2 % of walking a 320×240 view).
int chunks_per_tree(int trees, int threads, int pixels) {
  const int wanted = (2 * threads + trees - 1) / trees;
  return std::max(1, std::min(wanted, pixels / 1024));
}

}  // namespace

void arf_traverse_dense(const arf::Forest& forest, ConstImageView<float> view, ImageView<std::int32_t> leaves,
                        int threads) {
  const ArfKernels k = kernels_for_this_cpu();
  const DensePlanStorage s = plan_dense(view, leaves.row_stride);
  const ArfDensePlan& plan = s.plan;
  const int trees = forest.trees();
  const int chunks = chunks_per_tree(trees, threads, plan.count);
  const int units = trees * chunks;
  const int used = std::max(1, std::min(threads, units));
#pragma omp parallel num_threads(used) if (used > 1)
  {
    std::vector<ArfPackedNode> packed;
#pragma omp for schedule(dynamic, 1)
    for (int unit = 0; unit < units; ++unit) {
      const int t = unit / chunks, chunk = unit % chunks;
      std::int32_t* plane = leaves.row(0, t);
      const int begin = static_cast<int>(static_cast<long long>(plan.count) * chunk / chunks);
      const int end = static_cast<int>(static_cast<long long>(plan.count) * (chunk + 1) / chunks);
      if (chunk == 0) {
        for (std::int32_t offset : s.invalid_offset) plane[offset] = -1;
      }
      const std::int32_t root = forest.tree_first[t];
      if (forest.nodes[root].is_leaf()) {
        for (int p = begin; p < end; ++p) plane[plan.out_offset[p]] = root;
        continue;
      }
      pack_tree(forest, t, packed);
      k.dense_tree(packed.data(), root, plan, begin, end, plane);
    }
  }
}

void arf_traverse_views(const arf::Forest& forest, std::span<const reference::ArfView> views,
                        std::span<std::int32_t> reached) {
  reference::arf_traverse_views(forest, views, reached);
}

}  // namespace weft::simd
