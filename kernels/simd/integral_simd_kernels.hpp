// Integral-image row kernels, written once and compiled per SIMD target (see cmake/WeftSimd.cmake), each
// into its own namespace (weft::simd::sse4_2, ::avx2, ::avx512) so the copies never collide.
//
// Only raw pointers and xsimd (whose functions are templates on the target) are used here: an inline
// function shared with baseline code could otherwise be emitted with wide instructions and picked by the
// linker for everyone.
#pragma once

#include "simd_kernels_prologue.hpp"

#include "integral_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

// Four rows at a time, as four independent dependency chains, so the adder is never waiting on its own
// previous result; each chain still adds strictly left to right, as the specification orders.
template <class In, class Sum>
void row_prefixes(const In* __restrict src, std::ptrdiff_t src_stride, Sum* __restrict out, std::ptrdiff_t out_stride,
                  int width, int rows) {
  int r = 0;
  for (; r + 4 <= rows; r += 4) {
    const In* s0 = src + r * src_stride;
    const In* s1 = s0 + src_stride;
    const In* s2 = s1 + src_stride;
    const In* s3 = s2 + src_stride;
    Sum* o0 = out + r * out_stride;
    Sum* o1 = o0 + out_stride;
    Sum* o2 = o1 + out_stride;
    Sum* o3 = o2 + out_stride;
    Sum a0{0}, a1{0}, a2{0}, a3{0};
    o0[0] = o1[0] = o2[0] = o3[0] = Sum{0};
    for (int x = 0; x < width; ++x) {
      a0 += static_cast<Sum>(s0[x]);
      a1 += static_cast<Sum>(s1[x]);
      a2 += static_cast<Sum>(s2[x]);
      a3 += static_cast<Sum>(s3[x]);
      o0[x + 1] = a0;
      o1[x + 1] = a1;
      o2[x + 1] = a2;
      o3[x + 1] = a3;
    }
  }
  for (; r < rows; ++r) {
    const In* s = src + r * src_stride;
    Sum* o = out + r * out_stride;
    Sum a{0};
    o[0] = Sum{0};
    for (int x = 0; x < width; ++x) {
      a += static_cast<Sum>(s[x]);
      o[x + 1] = a;
    }
  }
}

template <class Sum>
void add_row_above(const Sum* __restrict above, Sum* __restrict row, int count) {
  using Batch = xsimd::batch<Sum, WEFT_SIMD_ARCH>;
  constexpr int lanes = static_cast<int>(Batch::size);
  int i = 0;
  for (; i + 2 * lanes <= count; i += 2 * lanes) {
    const Batch r0 = Batch::load_unaligned(row + i) + Batch::load_unaligned(above + i);
    const Batch r1 = Batch::load_unaligned(row + i + lanes) + Batch::load_unaligned(above + i + lanes);
    r0.store_unaligned(row + i);
    r1.store_unaligned(row + i + lanes);
  }
  for (; i < count; ++i) row[i] += above[i];
}

}  // namespace

template <class In, class Sum>
IntegralRowKernels<In, Sum> integral_row_kernels() {
  return {&row_prefixes<In, Sum>, &add_row_above<Sum>};
}

#define WEFT_INSTANTIATE(In, Sum) template IntegralRowKernels<In, Sum> integral_row_kernels<In, Sum>();
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_INSTANTIATE)
#undef WEFT_INSTANTIATE

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
