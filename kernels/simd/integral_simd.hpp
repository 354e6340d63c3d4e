// simd backend of integral images: the per-target row kernels and the multi-threaded schedule around them.
#pragma once

#include <cstddef>

#include "simd_target.hpp"
#include "weft/core/image.hpp"
#include "weft/core/integral_types.hpp"

namespace weft::simd {

// The two loops of an integral image, compiled per SIMD target (integral_simd_kernels.hpp).
template <class In, class Sum>
struct IntegralRowKernels {
  // For `rows` consecutive rows: out[0] = 0 and out[x + 1] = src[0] + … + src[x], added left to right.
  void (*row_prefixes)(const In* src, std::ptrdiff_t src_stride, Sum* out, std::ptrdiff_t out_stride, int width,
                       int rows);
  // row[i] += above[i] for i < count: accumulates the row prefixes down the columns.
  void (*add_row_above)(const Sum* above, Sum* row, int count);
};

// One definition per target, in integral_simd_kernels.hpp.
namespace sse4_2 {
template <class In, class Sum>
IntegralRowKernels<In, Sum> integral_row_kernels();
}
namespace avx2 {
template <class In, class Sum>
IntegralRowKernels<In, Sum> integral_row_kernels();
}
namespace avx512 {
template <class In, class Sum>
IntegralRowKernels<In, Sum> integral_row_kernels();
}

// The backend entry: the same additions, in the same order, as weft::reference::integral, spread over
// up to `threads` threads, one whole plane at a time each.
template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table, int threads);

}  // namespace weft::simd
