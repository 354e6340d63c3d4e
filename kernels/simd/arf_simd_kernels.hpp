// Dense Active Random Forest traversal kernels, written once and compiled per SIMD target (see
// cmake/WeftSimd.cmake), each into its own namespace (weft::simd::sse4_2, ::avx2, ::avx512).
//
// A vector holds consecutive pixels of a row; all lanes walk the same tree, each down its own path. Node
// fields are gathered from the flat node array (9 floats a node), the three probes from the view. A lane
// that reached a leaf keeps its node while the others go on. Each lane performs the reference's IEEE
// operations in its order (1/d once; multiply, floor, add; the differences of f2 left to right), and this file is
// compiled with -ffp-contract=off, so the leaves are the reference's bit for bit.
#pragma once

#include "simd_kernels_prologue.hpp"
#include <immintrin.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "arf_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Float = xsimd::batch<float, WEFT_SIMD_ARCH>;
using Int = xsimd::batch<std::int32_t, WEFT_SIMD_ARCH>;
using FloatMask = xsimd::batch_bool<float, WEFT_SIMD_ARCH>;
using IntMask = xsimd::batch_bool<std::int32_t, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Float::size);

IntMask as_int_mask(FloatMask m) {
  return xsimd::bitwise_cast<Int>(xsimd::bitwise_cast(m)) != Int(0);
}
FloatMask as_float_mask(IntMask m) { return xsimd::to_float(xsimd::bitwise_cast(m)) != Float(0.0f); }

// Hardware gathers: xsimd 8.1 falls back to a scalar loop for every gather on these targets (its AVX-512
// integer overloads never match, and its float ones were not selected either: perf showed
// detail::gather taking 30 % of the dense traversal), so the intrinsics are called directly.
Float gather(const float* base, Int index) {
#if defined(__AVX512F__)
  return _mm512_i32gather_ps(index, base, 4);
#elif defined(__AVX2__)
  return _mm256_i32gather_ps(base, index, 4);
#else
  return Float::gather(base, index);
#endif
}
Int gather(const std::int32_t* base, Int index) {
#if defined(__AVX512F__)
  return _mm512_i32gather_epi32(index, base, 4);
#elif defined(__AVX2__)
  return _mm256_i32gather_epi32(base, index, 4);
#else
  return Int::gather(base, index);
#endif
}

Int iota() {
  alignas(64) std::int32_t v[lanes];
  for (int i = 0; i < lanes; ++i) v[i] = i;
  return Int::load_aligned(v);
}

// The fields of the nodes at `node` (one per lane).
struct NodeFields {
  Float u[6];
  Float threshold;
  Int left;
  Int meta;
};

#if defined(__AVX512F__)
// Fields k and k + 1 of every lane's node from 64-bit gathers (element index `base` + k, 4-byte units; x86
// gathers need no alignment): half the elements of two 32-bit gathers, and AMD's gathers cost per element.
// Each qword holds field k in its low and field k + 1 in its high half; the shuffles sort them apart.
void gather_pair(const std::int32_t* words, __m512i base, int k, __m512i& first, __m512i& second) {
  const __m512i index = _mm512_add_epi32(base, _mm512_set1_epi32(k));
  const __m512i low = _mm512_i32gather_epi64(_mm512_castsi512_si256(index), words, 4);
  const __m512i high = _mm512_i32gather_epi64(_mm512_extracti64x4_epi64(index, 1), words, 4);
  const __m512i even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  const __m512i odd = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
  first = _mm512_permutex2var_epi32(low, even, high);
  second = _mm512_permutex2var_epi32(low, odd, high);
}

NodeFields gather_node(const arf::Node* nodes, Int node) {
  const std::int32_t* words = reinterpret_cast<const std::int32_t*>(nodes);
  const __m512i base = node * Int(arf::node_fields);
  __m512i field[arf::node_fields - 1];
  for (int k = 0; k + 1 < arf::node_fields; k += 2) gather_pair(words, base, k, field[k], field[k + 1]);
  NodeFields n;
  for (int k = 0; k < 6; ++k) n.u[k] = Float(_mm512_castsi512_ps(field[k]));
  n.threshold = Float(_mm512_castsi512_ps(field[6]));
  n.left = Int(field[arf::node_field_left]);
  n.meta = gather(words, Int(base) + Int(arf::node_field_meta));
  return n;
}
#else
NodeFields gather_node(const arf::Node* nodes, Int node) {
  const float* f = reinterpret_cast<const float*>(nodes);
  const std::int32_t* i = reinterpret_cast<const std::int32_t*>(nodes);
  const Int base = node * Int(arf::node_fields);
  NodeFields n;
  for (int k = 0; k < 6; ++k) n.u[k] = gather(f, base + Int(k));
  n.threshold = gather(f, base + Int(6));
  n.left = gather(i, base + Int(arf::node_field_left));
  n.meta = gather(i, base + Int(arf::node_field_meta));
  return n;
}
#endif

// I_c(qx, qy) per lane, or the channel's background outside the view or on a NaN (reference::probe).
Float probe(const ArfDenseRow& view, Int channel_offset, Float background, Float qx, Float qy) {
  const FloatMask inside = (qx >= Float(0.0f)) & (qx < Float(static_cast<float>(view.width))) &
                           (qy >= Float(0.0f)) & (qy < Float(static_cast<float>(view.height)));
  const Int ix = xsimd::to_int(xsimd::select(inside, qx, Float(0.0f)));
  const Int iy = xsimd::to_int(xsimd::select(inside, qy, Float(0.0f)));
  const Int index = xsimd::select(as_int_mask(inside), channel_offset + iy * Int(view.row_stride) + ix, Int(0));
  const Float v = gather(view.data, index);
  return xsimd::select(inside & !xsimd::isnan(v), v, background);
}

// One step of every active lane: the test at the lane's node, then left or left + 1.
Int step(const NodeFields& n, const ArfDenseRow& view, Float x, Float y, Float inverse_depth) {
  const Int channel = (n.meta >> 8) & Int(0xFF);
  const Int test = n.meta & Int(0xFF);
  const IntMask on_depth = channel == Int(static_cast<int>(arf::Channel::depth));
  const Float background = xsimd::select(as_float_mask(on_depth), Float(arf::background_depth_m),
                                         Float(arf::background_curvature));
  const Int channel_offset = channel * Int(view.plane_stride);
  Float value[3];
  for (int k = 0; k < 3; ++k) {
    const Float qx = x + xsimd::floor(n.u[2 * k] * inverse_depth);
    const Float qy = y + xsimd::floor(n.u[2 * k + 1] * inverse_depth);
    value[k] = probe(view, channel_offset, background, qx, qy);
  }
  const Float f1 = value[0] - value[1];
  const Float f2 = (value[0] - value[2]) - (value[2] - value[1]);
  const Float f3 = xsimd::abs(value[0]);
  const FloatMask is_two = as_float_mask(test == Int(static_cast<int>(arf::PixelTest::two_pixel)));
  const FloatMask is_three = as_float_mask(test == Int(static_cast<int>(arf::PixelTest::three_pixel)));
  const Float f = xsimd::select(is_two, f1, xsimd::select(is_three, f2, f3));
  return n.left + xsimd::select(as_int_mask(f > n.threshold), Int(1), Int(0));
}

// Vectors of pixels walked together: a step's gathers wait on memory (the node gather's latency dominated
// a profile of one vector at a time), and independent vectors let the core overlap them.
constexpr int vectors_in_flight = 4;

// The pixels of `vectors_in_flight` vectors, each lane with its own position, 1/d and validity.
struct PixelGroup {
  Float x[vectors_in_flight];
  Float inverse_depth[vectors_in_flight];
  IntMask valid[vectors_in_flight];
};

void traverse(const arf::Node* nodes, std::int32_t root, const ArfDenseRow& view, const PixelGroup& g, Float y,
              Int (&node)[vectors_in_flight]) {
  NodeFields n[vectors_in_flight];
  IntMask active[vectors_in_flight];
  bool any = false;
  for (int v = 0; v < vectors_in_flight; ++v) {
    node[v] = Int(root);
    n[v] = gather_node(nodes, node[v]);
    active[v] = g.valid[v] & (n[v].left >= Int(0));
    any |= xsimd::any(active[v]);
  }
  while (any) {
    any = false;
    for (int v = 0; v < vectors_in_flight; ++v) {
      if (!xsimd::any(active[v])) continue;  // every lane at its leaf: no gathers for it while others go on
      node[v] = xsimd::select(active[v], step(n[v], view, g.x[v], y, g.inverse_depth[v]), node[v]);
      n[v] = gather_node(nodes, node[v]);
      active[v] = active[v] & (n[v].left >= Int(0));
      any |= xsimd::any(active[v]);
    }
  }
  for (int v = 0; v < vectors_in_flight; ++v) node[v] = xsimd::select(g.valid[v], node[v], Int(-1));
}

// The pixels x0 … x0 + group − 1 of row y: position, 1/d (one division per pixel) and validity.
PixelGroup pixel_group(const ArfDenseRow& view, int x0, int y) {
  const Int lane = iota();
  const float* depth_row = view.data + static_cast<std::ptrdiff_t>(y) * view.row_stride;
  PixelGroup g;
  for (int v = 0; v < vectors_in_flight; ++v) {
    const Int xs = lane + Int(x0 + v * lanes);
    const IntMask in_row = xs < Int(view.width);
    const Float depth = gather(depth_row, xsimd::min(xs, Int(view.width - 1)));
    const FloatMask depth_ok = (depth > Float(0.0f)) & (depth < Float(std::numeric_limits<float>::infinity()));
    g.valid[v] = in_row & as_int_mask(depth_ok);
    g.inverse_depth[v] = Float(1.0f) / depth;
    g.x[v] = xsimd::to_float(xs);
  }
  return g;
}

// Tree-major: every pixel of rows [y0, y1) walks this one tree before the caller moves to the next, so the
// tree's nodes (≈ 90 kB at depth 20) stay in L1/L2 and the rows' probes stay in cache, instead of the whole
// 9-MB forest streaming past every group of pixels.
void dense_tile(const arf::Node* nodes, std::int32_t root, const ArfDenseRow& view, int y0, int y1,
                std::int32_t* leaves, std::ptrdiff_t leaves_row_stride) {
  constexpr int group_pixels = lanes * vectors_in_flight;
  for (int y = y0; y < y1; ++y) {
    const Float yf(static_cast<float>(y));
    std::int32_t* out_row = leaves + static_cast<std::ptrdiff_t>(y) * leaves_row_stride;
    for (int x0 = 0; x0 < view.width; x0 += group_pixels) {
      const PixelGroup g = pixel_group(view, x0, y);
      Int node[vectors_in_flight];
      traverse(nodes, root, view, g, yf, node);
      alignas(64) std::int32_t out[group_pixels];
      for (int v = 0; v < vectors_in_flight; ++v) node[v].store_aligned(out + v * lanes);
      const int count = std::min(group_pixels, view.width - x0);
      std::memcpy(out_row + x0, out, sizeof(std::int32_t) * static_cast<std::size_t>(count));
    }
  }
}

}  // namespace

ArfKernels arf_kernels() { return {dense_tile}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
