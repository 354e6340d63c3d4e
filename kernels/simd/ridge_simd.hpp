// simd backend of the multiscale ridge filter: each step of the spec as a row kernel vectorized across x,
// compiled per ISA, and a schedule that streams horizontal strips of the image through all steps.
#pragma once

#include <vector>

#include "simd_target.hpp"
#include "weft/core/image.hpp"

namespace weft::simd {

// Where one row's Sobel step writes: the slopes' products (step 3's input) and the slopes as interleaved
// (gx, gy) pairs for step 5, 2·(width + 1) floats with the last pixel repeated.
struct RidgeSobelRow {
  float* gxx;
  float* gxy;
  float* gyy;
  float* pairs;
};

// The gradients and one row of the structure matrix that step 5 of the spec reads.
struct RidgeResponseRow {
  const float* pairs;  // (gx, gy) pairs, row i holding image row first_pair_row + i, pair_stride floats a
                       // row; the rows the samples of row y can reach are present, and below the image's
                       // last row one more repeating it (the spec's clamped y1 = min(y0 + 1, H − 1))
  int pair_stride;
  int first_pair_row;
  const float* jxx;  // row y of the smoothed products
  const float* jxy;
  const float* jyy;
  float* response;  // row y of the four output planes, updated where this scale is better (step 6)
  float* normal_x;
  float* normal_y;
  float* sigma_out;
  int width;
  int height;
  int y;
  float sigma;
};

// One fine row y of step M: the coarse level's row j = y / 2 merged into row y of the level below.
struct RidgeMergeRow {
  const float* column;    // the response interpolated down the columns to row y, for i ∈ [−1, coarse_width
                          // + 1] (the end pixels repeated)
  const float* response;  // row j of the coarse maps
  const float* normal_x;
  const float* normal_y;
  const float* sigma;
  int coarse_width;
  float* scratch;      // 5·merge_scratch_floats(coarse_width) floats
  float* const* fine;  // row y of the four fine planes, `width` ≤ 2·coarse_width pixels
  int width;
  bool fresh;  // the fine level has no scales: its maps are taken as 0, not read
};

// Floats per plane of RidgeMergeRow::scratch: the coarse row widened to fine pixels, padded for a vector.
inline int merge_scratch_floats(int coarse_width) { return 2 * coarse_width + 32; }

// The most rows one column pass of any target makes.
inline constexpr int max_column_outputs = 8;

struct RidgeKernels {
  // Step 0 for one row: in[x], or 0 where it is NaN, into out[x].
  void (*holes_to_zero)(const float* in, float* out, int width);
  // The end of the spec's output: the four planes[p] of one row set to 0 where that row's height is NaN.
  void (*clear_holes)(const float* height, float* const* planes, int width);
  // Step 1 along a row: out[x] = w0·in[x] + Σ_{k=1..r} wk·(in[x−k] + in[x+k]), x ∈ [0, width), where
  // `padded` points at in[−r] (r replicated pixels on each side).
  void (*smooth_row)(const float* padded, float* out, int width, const float* w, int radius);
  // Rows a column pass makes at most, for the schedule (≤ max_column_outputs): more share each row read,
  // as long as their sums fit in the target's registers.
  int column_outputs;
  // Step 1 down the columns for `outputs` ∈ [1, column_outputs] consecutive rows y + o into out[o]:
  // rows[j] is row y − r + j (already clamped), j ∈ [0, 2r + outputs).
  void (*smooth_columns)(const float* const* rows, float* const* out, int outputs, int width, const float* w,
                         int radius);
  // Steps 2–3 for one row: Sobel slopes and their products, from the smoothed rows above, at and below.
  void (*sobel_row)(const float* above, const float* row, const float* below, int width, const RidgeSobelRow& out);
  // Steps 4–6 for one row.
  void (*response_row)(const RidgeResponseRow& row);
  // Step M down the columns at an odd fine row: out[i] = halfway(rows[0][i], …, rows[3][i]) from the
  // coarse rows j − 1 to j + 2 (already clamped).
  void (*merge_columns)(const float* const* rows, float* out, int width);
  // Step M for one fine row.
  void (*merge_row)(const RidgeMergeRow& row);
};

// One definition per target, in ridge_simd_kernels.hpp.
namespace sse4_2 {
RidgeKernels ridge_kernels();
}
namespace avx2 {
RidgeKernels ridge_kernels();
}
namespace avx512 {
RidgeKernels ridge_kernels();
}

// The backend entry: the function of kernels/include/weft/kernels/ridge.hpp on up to `threads` threads.
void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels,
           int threads);

}  // namespace weft::simd
