// Dense Active Random Forest traversal kernels, written once and compiled per SIMD target (see
// cmake/WeftSimd.cmake), each into its own namespace (weft::simd::sse4_2, ::avx2, ::avx512).
//
// A vector's lanes walk one tree, each with its own pixel down its own path. A lane whose step reaches a
// leaf (known from the parent's word, so leaves are never fetched) writes its result and takes the next
// pixel of the plan at the root: no lane idles while the deepest path of a vector finishes, and invalid
// pixels never occupy one. Node fields are gathered from the packed tree, the three probes from the padded
// view at clamped positions (no bounds or NaN tests, ArfDensePlan). Each lane performs the reference's IEEE
// operations in its order (1/d once; multiply, floor, add; the differences of f2 left to right), and this
// file is compiled with -ffp-contract=off, so the leaves are the reference's bit for bit.
#pragma once

#include <immintrin.h>
#include "simd_kernels_prologue.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "arf_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Float = xsimd::batch<float, WEFT_SIMD_ARCH>;
using Int = xsimd::batch<std::int32_t, WEFT_SIMD_ARCH>;
using FloatMask = xsimd::batch_bool<float, WEFT_SIMD_ARCH>;
using IntMask = xsimd::batch_bool<std::int32_t, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Float::size);
static_assert(lanes <= 32, "lane masks are 32-bit words");

IntMask as_int_mask(FloatMask m) { return xsimd::bitwise_cast<Int>(xsimd::bitwise_cast(m)) != Int(0); }
FloatMask as_float_mask(IntMask m) { return xsimd::to_float(xsimd::bitwise_cast(m)) != Float(0.0f); }

// Bit l of the result is lane l of m.
std::uint32_t bits(IntMask m) {
#if defined(__AVX512F__)
  return static_cast<__mmask16>(m);
#elif defined(__AVX2__)
  return static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(m)));
#else
  return static_cast<std::uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(m)));
#endif
}

// base[index] in the lanes of m, 0 in the others, whose loads are skipped (measured faster than loading
// every lane). xsimd 8.1 falls back to a scalar loop for every gather on these targets (a profile showed
// its detail::gather taking 30 % of the dense traversal), so the intrinsics are called directly.
Float gather_where(const float* base, Int index, IntMask m) {
#if defined(__AVX512F__)
  return _mm512_mask_i32gather_ps(_mm512_setzero_ps(), static_cast<__mmask16>(m), index, base, 4);
#elif defined(__AVX2__)
  return _mm256_mask_i32gather_ps(_mm256_setzero_ps(), base, index, _mm256_castsi256_ps(m), 4);
#else
  return xsimd::select(as_float_mask(m), Float::gather(base, index), Float(0.0f));
#endif
}

// The packed fields of each lane's node.
struct NodeFields {
  Float u[6];
  Float threshold;
  Int word;
};

#if defined(__AVX512F__) || defined(__AVX2__)
// Each lane's node by one 32-byte load (a node is 8 fields), then an 8 × 8 transpose of fields against
// nodes: 16 loads and 24 shuffles where gathering the fields took 8 gathers of 8 qwords, about 4× the time
// on the AMD EPYC that gave seed 002's targets their figures here (its gathers cost per element).
#if defined(__AVX512F__)
using Row = __m512;
// Row k holds node k in its low and node k + 8 in its high 256 bits; both halves transpose at once.
Row load_rows(const ArfPackedNode* nodes, const std::int32_t* index, int k) {
  const __m256 low = _mm256_loadu_ps(nodes[index[k]].u), high = _mm256_loadu_ps(nodes[index[k + 8]].u);
  return _mm512_insertf32x8(_mm512_castps256_ps512(low), high, 1);
}
Row unpack_low(Row a, Row b) { return _mm512_unpacklo_ps(a, b); }
Row unpack_high(Row a, Row b) { return _mm512_unpackhi_ps(a, b); }
template <int imm>
Row shuffle(Row a, Row b) {
  return _mm512_shuffle_ps(a, b, imm);
}
// The low (high) 128 bits of a and b in each 256-bit half: _mm256_permute2f128_ps per half.
Row halves_low(Row a, Row b) {
  return _mm512_permutex2var_ps(a, _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27), b);
}
Row halves_high(Row a, Row b) {
  return _mm512_permutex2var_ps(a, _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31), b);
}
#else
using Row = __m256;
Row load_rows(const ArfPackedNode* nodes, const std::int32_t* index, int k) {
  return _mm256_loadu_ps(nodes[index[k]].u);
}
Row unpack_low(Row a, Row b) { return _mm256_unpacklo_ps(a, b); }
Row unpack_high(Row a, Row b) { return _mm256_unpackhi_ps(a, b); }
template <int imm>
Row shuffle(Row a, Row b) {
  return _mm256_shuffle_ps(a, b, imm);
}
Row halves_low(Row a, Row b) { return _mm256_permute2f128_ps(a, b, 0x20); }
Row halves_high(Row a, Row b) { return _mm256_permute2f128_ps(a, b, 0x31); }
#endif

[[gnu::always_inline]] inline NodeFields fetch(const ArfPackedNode* nodes, Int node) {
  alignas(64) std::int32_t index[lanes];
  node.store_aligned(index);
  Row r[8], t[8], s[8];
  for (int k = 0; k < 8; ++k) r[k] = load_rows(nodes, index, k);
  for (int k = 0; k < 8; k += 2) {
    t[k] = unpack_low(r[k], r[k + 1]);
    t[k + 1] = unpack_high(r[k], r[k + 1]);
  }
  for (int k = 0; k < 8; k += 4) {
    s[k] = shuffle<0x44>(t[k], t[k + 2]);
    s[k + 1] = shuffle<0xEE>(t[k], t[k + 2]);
    s[k + 2] = shuffle<0x44>(t[k + 1], t[k + 3]);
    s[k + 3] = shuffle<0xEE>(t[k + 1], t[k + 3]);
  }
  Row field[8];
  for (int k = 0; k < 4; ++k) {
    field[k] = halves_low(s[k], s[k + 4]);
    field[k + 4] = halves_high(s[k], s[k + 4]);
  }
  NodeFields n;
  for (int k = 0; k < 6; ++k) n.u[k] = Float(field[k]);
  n.threshold = Float(field[6]);
  n.word = xsimd::bitwise_cast<Int>(Float(field[7]));
  return n;
}
#else
[[gnu::always_inline]] inline NodeFields fetch(const ArfPackedNode* nodes, Int node) {
  const float* f = reinterpret_cast<const float*>(nodes);
  const Int base = node << 3;
  NodeFields n;
  for (int k = 0; k < 6; ++k) n.u[k] = Float::gather(f, base + Int(k));
  n.threshold = Float::gather(f, base + Int(6));
  n.word = xsimd::bitwise_cast<Int>(Float::gather(f, base + Int(7)));
  return n;
}
#endif

// A vector of lanes, each walking its own pixel: the split node it is at (index within the tree) and its
// fields, the pixel's position, 1 / depth and result offset. Inactive lanes (no pixel left) step along
// harmlessly at valid nodes and are never written out.
struct Lanes {
  Int node;
  NodeFields n;
  Float x, y, inverse_depth;
  Int out;
  IntMask active;
};

// Position q + floor(u · r) clamped into [−1, limit]: NaN and everything below 0 to −1, everything at or
// past the limit to it, so the padded view's border holds the background for all of them.
Int clamped(Float q, Float u, Float inverse_depth, Float limit) {
  const Float p = q + xsimd::floor(u * inverse_depth);
  return xsimd::to_int(xsimd::select(p >= Float(0.0f), xsimd::min(p, limit), Float(-1.0f)));
}

// One step of every lane: the test at its node (seed 002 §IV-B), then the child f > threshold picks;
// `leaf` tells the lanes whose child is a leaf.
[[gnu::always_inline]] inline Int step(const Lanes& l, const ArfDensePlan& plan, IntMask& leaf) {
  const NodeFields& n = l.n;
  const Int test = n.word & Int(3);
  const Int channel = (n.word >> arf_word_channel_shift) & Int(1);
  // (x + 1, y + 1) of the padded plane is view pixel (x, y): origin = one row and one column in.
  const Int origin = channel * Int(plan.padded_plane) + Int(plan.padded_row + 1);
  const Float width(static_cast<float>(plan.width)), height(static_cast<float>(plan.height));
  // Probes a test does not use cannot change its f: their loads are skipped (f3 reads u1, f1 u1 and u2).
  const IntMask needed[3] = {Int(0) == Int(0), test != Int(static_cast<int>(arf::PixelTest::one_pixel)),
                             test == Int(static_cast<int>(arf::PixelTest::three_pixel))};
  Float value[3];
  for (int k = 0; k < 3; ++k) {
    const Int qx = clamped(l.x, n.u[2 * k], l.inverse_depth, width);
    const Int qy = clamped(l.y, n.u[2 * k + 1], l.inverse_depth, height);
    value[k] = gather_where(plan.padded, origin + qy * Int(plan.padded_row) + qx, needed[k] & l.active);
  }
  const Float f1 = value[0] - value[1];
  const Float f2 = (value[0] - value[2]) - (value[2] - value[1]);
  const Float f3 = xsimd::abs(value[0]);
  const FloatMask is_two = as_float_mask(test == Int(static_cast<int>(arf::PixelTest::two_pixel)));
  const FloatMask is_three = as_float_mask(test == Int(static_cast<int>(arf::PixelTest::three_pixel)));
  const Float f = xsimd::select(is_two, f1, xsimd::select(is_three, f2, f3));
  const IntMask right = as_int_mask(f > n.threshold);
  const Int leaf_bit = xsimd::select(right, n.word >> arf_word_right_leaf_shift, n.word >> arf_word_left_leaf_shift);
  leaf = (leaf_bit & Int(1)) != Int(0);
  return (n.word >> arf_word_left_shift) + xsimd::select(right, Int(1), Int(0));
}

// The lanes in `done` write their leaf (global index) to their pixel's result.
[[gnu::always_inline]] inline void write_leaves(std::uint32_t done, Int child, Int out, std::int32_t tree_first,
                                                std::int32_t* leaves) {
  alignas(64) std::int32_t c[lanes], o[lanes];
  child.store_aligned(c);
  out.store_aligned(o);
  for (; done != 0; done &= done - 1) {
    const int l = std::countr_zero(done);
    leaves[o[l]] = tree_first + c[l];
  }
}

// The lanes in `done` take the plan's next pixels at the root (node 0), in lane order; those left without
// one become inactive.
[[gnu::always_inline]] inline void refill(Lanes& l, std::uint32_t done, const ArfDensePlan& plan, int& next, int end) {
  const int take = std::min(std::popcount(done), end - next);
#if defined(__AVX512F__)
  const auto fill = static_cast<__mmask16>(_pdep_u32((1u << take) - 1u, done));
  l.x = _mm512_mask_expand_ps(l.x, fill, _mm512_loadu_ps(plan.x + next));
  l.y = _mm512_mask_expand_ps(l.y, fill, _mm512_loadu_ps(plan.y + next));
  l.inverse_depth = _mm512_mask_expand_ps(l.inverse_depth, fill, _mm512_loadu_ps(plan.inverse_depth + next));
  l.out = _mm512_mask_expand_epi32(l.out, fill, _mm512_loadu_si512(plan.out_offset + next));
  l.node = _mm512_mask_mov_epi32(l.node, done, _mm512_setzero_si512());
  l.active = static_cast<__mmask16>((bits(l.active) & ~done) | fill);
#else
  alignas(64) float x[lanes], y[lanes], r[lanes];
  alignas(64) std::int32_t out[lanes], node[lanes], active[lanes];
  l.x.store_aligned(x);
  l.y.store_aligned(y);
  l.inverse_depth.store_aligned(r);
  l.out.store_aligned(out);
  l.node.store_aligned(node);
  const std::uint32_t was_active = bits(l.active);
  for (int lane = 0; lane < lanes; ++lane) active[lane] = (was_active >> lane & 1u) ? -1 : 0;
  int taken = 0;
  for (; done != 0; done &= done - 1) {
    const int lane = std::countr_zero(done);
    node[lane] = 0;
    active[lane] = taken < take ? -1 : 0;
    if (taken < take) {
      x[lane] = plan.x[next + taken];
      y[lane] = plan.y[next + taken];
      r[lane] = plan.inverse_depth[next + taken];
      out[lane] = plan.out_offset[next + taken];
    }
    ++taken;
  }
  l.x = Float::load_aligned(x);
  l.y = Float::load_aligned(y);
  l.inverse_depth = Float::load_aligned(r);
  l.out = Int::load_aligned(out);
  l.node = Int::load_aligned(node);
  l.active = Int::load_aligned(active) != Int(0);
#endif
  next += take;
}

// Vectors of lanes walked together: a step's gathers wait on memory, and independent vectors let the core
// overlap them (2 measured as fast as 4 and faster than 1 on the contended 2-core EPYC; 4 interleaved
// stage by stage, all probe gathers side by side, was no faster).
constexpr int vectors_in_flight = 2;

void dense_tree(const ArfPackedNode* nodes, std::int32_t tree_first, const ArfDensePlan& plan, int begin, int end,
                std::int32_t* leaves) {
  constexpr std::uint32_t all = lanes == 32 ? ~0u : (1u << lanes) - 1u;
  Lanes group[vectors_in_flight];
  int next = begin;
  for (Lanes& l : group) {
    l.node = Int(0);
    l.x = l.y = l.inverse_depth = Float(0.0f);
    l.out = Int(0);
    l.active = Int(0) != Int(0);
    refill(l, all, plan, next, end);
    l.n = fetch(nodes, l.node);
  }
  for (bool any = true; any;) {
    any = false;
    for (Lanes& l : group) {
      const std::uint32_t active = bits(l.active);
      if (active == 0) continue;
      any = true;
      IntMask leaf;
      l.node = step(l, plan, leaf);
      const std::uint32_t done = bits(leaf) & active;
      if (done != 0) {
        write_leaves(done, l.node, l.out, tree_first, leaves);
        refill(l, done, plan, next, end);
      }
      l.n = fetch(nodes, l.node);
    }
  }
}

}  // namespace

ArfKernels arf_kernels() { return {dense_tree}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
