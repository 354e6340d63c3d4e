// simd backend of Zhang-Suen thinning: bit-parallel sub-iterations (64 pixels a word, several words a
// vector) and a schedule that revisits only words whose neighbourhood changed.
#pragma once

#include <cstdint>

#include "simd_target.hpp"
#include "weft/core/image.hpp"

namespace weft::simd {

// A binary image packed one bit a pixel: bit b of word i of row y is pixel (64·i + b, y). Every row has a
// zero guard word on each side and there is a zero guard row above and below, so the 3×3 neighbourhood of
// any word is addressable without a test; bits past the image width are 0 and, being background, stay 0.
struct ZhangSuenKernels {
  // One sub-iteration on words [first, first + count) of a row, reading rows above/row/below of the state
  // before the sub-iteration (pointers to word 0): out[i] = row[i] with the deletable pixels cleared, and
  // changed[i] = 1 when any pixel of word i was deleted, else 0. Returns whether any pixel was deleted.
  bool (*subiteration_words)(const std::uint64_t* above, const std::uint64_t* row, const std::uint64_t* below,
                             std::uint64_t* out, std::uint8_t* changed, int first, int count, bool second_subiteration);
};

// One definition per target, in zhang_suen_simd_kernels.hpp.
namespace sse4_2 {
ZhangSuenKernels zhang_suen_kernels();
}
namespace avx2 {
ZhangSuenKernels zhang_suen_kernels();
}
namespace avx512 {
ZhangSuenKernels zhang_suen_kernels();
}

// The backend entry: the same sub-iterations as weft::reference::zhang_suen, rows shared among up to
// `threads` threads. Returns the number of iterations that deleted at least one pixel.
int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton, int threads);

}  // namespace weft::simd
