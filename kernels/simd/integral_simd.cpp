// The simd integral image's schedule: which target's kernels run, and how planes are shared among threads.
// Each plane performs the reference's additions in the reference's order, so the result does not depend on
// the thread count.
#include "integral_simd.hpp"

#include <algorithm>
#include <cstdint>

#include "weft/core/error.hpp"

namespace weft::simd {
namespace {

template <class In, class Sum>
IntegralRowKernels<In, Sum> kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::integral_row_kernels<In, Sum>, avx2::integral_row_kernels<In, Sum>,
                            avx512::integral_row_kernels<In, Sum>);
}

// Rows per block: the block's row prefixes stay in L1/L2 while they are accumulated down the columns.
constexpr int block_rows = 8;

template <class In, class Sum>
void zero_top_row(ImageView<Sum> table, int plane) {
  std::fill_n(table.row(0, plane), table.width, Sum{0});
}

// One plane on one thread: row prefixes of a block of rows, then that block added down the columns.
template <class In, class Sum>
void plane_on_one_thread(const IntegralRowKernels<In, Sum>& k, ConstImageView<In> src, ImageView<Sum> table,
                         int plane) {
  zero_top_row<In>(table, plane);
  for (int y0 = 0; y0 < src.height; y0 += block_rows) {
    const int rows = std::min(block_rows, src.height - y0);
    k.row_prefixes(src.row(y0, plane), src.row_stride, table.row(y0 + 1, plane), table.row_stride, src.width, rows);
    for (int r = 0; r < rows; ++r) {
      k.add_row_above(table.row(y0 + r, plane) + 1, table.row(y0 + r + 1, plane) + 1, src.width);
    }
  }
}

}  // namespace

template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table, int threads) {
  const IntegralRowKernels<In, Sum> k = kernels_for_this_cpu<In, Sum>();
  // Planes are shared among threads; a plane is never split. Splitting one 640x480 plane over two threads
  // (rows for the prefixes, then columns for the accumulation) measured 2.3x slower than one thread: the
  // second pass over the table costs more memory traffic than the shared work saves.
  const int used_threads = std::max(1, std::min(threads, src.planes));
#pragma omp parallel for num_threads(used_threads) schedule(static)
  for (int p = 0; p < src.planes; ++p) plane_on_one_thread(k, src, table, p);
}

#define WEFT_INSTANTIATE(In, Sum) template void integral<In, Sum>(ConstImageView<In>, ImageView<Sum>, int);
WEFT_INTEGRAL_TYPE_PAIRS(WEFT_INSTANTIATE)
#undef WEFT_INSTANTIATE

}  // namespace weft::simd
