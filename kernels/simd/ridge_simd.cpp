// The simd ridge-filter schedule: the image is cut into one horizontal strip per thread, and each strip is
// streamed row by row through every step of every scale (rows of heights smoothed, columns smoothed,
// Sobel, products smoothed along rows, then down columns, response), each step keeping only the rows its
// successor still reads in a small ring. Column passes make several rows at a time (8 with AVX-512, 4
// otherwise), so that each ring row fetched from L2 serves all of them; ring rows start on cache lines.
// Nothing waits for another thread: a strip recomputes the rows of its neighbours that its own rows depend
// on (the halo, 2r + 1 rows of the cheap first steps and r of the rest), and the intermediate planes stay
// in the core's cache instead of streaming through memory. The output rows are cleared by the first scale
// and their holes by the last one, each while the row is in cache.
//
// Every output pixel is computed by the same operations whichever strip holds it, so the result does not
// depend on the thread count.
#include "ridge_simd.hpp"

#include <algorithm>
#include <string>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "weft/core/error.hpp"
#include "weft/core/gaussian_kernel.hpp"

namespace weft::simd {
namespace {

RidgeKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::ridge_kernels, avx2::ridge_kernels, avx512::ridge_kernels);
}

// Fewer rows than this per strip and its halo costs more than the thread saves.
constexpr int min_rows_per_strip = 16;

// Rows start on a cache line, so that the column passes' vector loads never straddle two (an AVX-512 load
// at an odd offset always does, and then costs two).
constexpr std::size_t line_floats = 16;
using AlignedFloats = std::vector<float, xsimd::aligned_allocator<float, line_floats * sizeof(float)>>;

std::size_t aligned_stride(int width) {
  return (static_cast<std::size_t>(width) + line_floats - 1) / line_floats * line_floats;
}

// The last `size` rows of one plane produced in order; row y lives in slot y mod size.
struct Ring {
  AlignedFloats values;
  std::size_t stride = 0;
  int size = 0;

  void reset(int width, int rows) {
    stride = aligned_stride(width);
    size = rows;
    values.resize(stride * rows);
  }
  float* row(int y) { return values.data() + static_cast<std::size_t>(y % size) * stride; }
};

// One thread's buffers, kept per thread so that repeated calls (a camera stream) neither allocate nor fault
// in fresh pages.
struct StripWorkspace {
  std::vector<float> padded;       // one row with `radius` replicated pixels on each side, 3 of them
  Ring height_rows;                // step 1's row pass over the heights: 2r + column_rows rows
  Ring smoothed;                   // S: the 3 rows Sobel reads and the ones made with the last of them
  Ring product_rows[3];            // step 3's row pass over gx·gx, gx·gy, gy·gy: 2r + column_rows rows each
  std::vector<float> pairs;        // (gx, gy) of the strip's rows and its halo, for step 5
  AlignedFloats structure;         // J of the current column_rows rows: jxx, jxy, jyy of row y, then y + 1, …
  std::vector<const float*> taps;  // the rows one column pass reads
};

struct Geometry {
  int width;
  int height;
  int clamp_row(int y) const { return std::clamp(y, 0, height - 1); }
};

// Where a scale stands in the order of the sigmas: the first one clears each output row just before its
// response step reads it, and the last one clears the holes of each row right after it, while the row is
// still in cache (done as separate passes over the strip, both went out to memory).
struct ScaleRole {
  bool first;
  bool last;
};

// One scale over the rows [y0, y1) of the output. Each produce_*_to(y) makes its step's rows up to y,
// asking the step before it for the rows it reads. Column passes make column_rows rows at a time (the
// kernels' column_outputs: each row of a ring they read serves all of them; the rings hold 2r + column_rows
// rows for that), so a step may run column_rows − 1 rows ahead of what was asked.
class StripScale {
 public:
  StripScale(const RidgeKernels& k, ConstImageView<float> height, const std::vector<float>& w, float sigma,
             ScaleRole role, int y0, int y1, StripWorkspace& ws)
      : k_(k), in_(height), g_{height.width, height.height}, w_(w), radius_(static_cast<int>(w.size()) - 1),
        sigma_(sigma), role_(role), column_rows_(k.column_outputs), y0_(y0), y1_(y1), ws_(ws) {
    const int r = radius_, width = g_.width;
    first_gradient_row_ = std::max(0, y0 - r);
    next_gradient_ = first_gradient_row_;
    next_smoothed_ = std::max(0, next_gradient_ - 1);
    next_height_row_ = std::max(0, next_smoothed_ - r);
    const int gradient_rows = std::min(g_.height, y1 + r) - first_gradient_row_ + 1;  // + the repeated last row
    pair_stride_ = 2 * (width + 1);
    ws_.pairs.resize(static_cast<std::size_t>(pair_stride_) * gradient_rows);
    ws_.padded.resize(3 * (static_cast<std::size_t>(width) + 2 * r));
    ws_.height_rows.reset(width, 2 * r + column_rows_);
    ws_.smoothed.reset(width, column_rows_ + 2);
    for (Ring& ring : ws_.product_rows) ring.reset(width, 2 * r + column_rows_);
    ws_.structure.resize(3 * static_cast<std::size_t>(column_rows_) * aligned_stride(width));
    ws_.taps.resize(2 * static_cast<std::size_t>(r) + column_rows_);
  }

  void run(ImageView<float> maps) {
    const std::size_t width = aligned_stride(g_.width);
    for (int y = y0_; y < y1_; y += column_rows_) {
      const int rows = std::min(column_rows_, y1_ - y);
      produce_gradients_to(std::min(g_.height - 1, y + rows - 1 + radius_));
      for (int p = 0; p < 3; ++p) {
        float* out[max_column_outputs];
        for (int o = 0; o < rows; ++o) out[o] = ws_.structure.data() + (3 * o + p) * width;
        column_pass(ws_.product_rows[p], y, rows, out);
      }
      for (int o = 0; o < rows; ++o) respond(y + o, ws_.structure.data() + 3 * o * width, maps);
    }
  }

 private:
  // Replicates the `radius_` pixels beyond each end of the row that starts at `padded` + radius_.
  void replicate_ends(float* padded) const {
    std::fill_n(padded, radius_, padded[radius_]);
    std::fill_n(padded + radius_ + g_.width, radius_, padded[radius_ + g_.width - 1]);
  }

  // Step 0 and step 1's row pass over the heights.
  void produce_height_rows_to(int y) {
    for (; next_height_row_ <= y; ++next_height_row_) {
      const float* in = in_.row(next_height_row_);
      float* padded = ws_.padded.data();
      k_.holes_to_zero(in, padded + radius_, g_.width);
      replicate_ends(padded);
      k_.smooth_row(padded, ws_.height_rows.row(next_height_row_), g_.width, w_.data(), radius_);
    }
  }

  // Steps 4–6 at row y from its structure rows `j` (jxx, jxy, jyy, one row each).
  void respond(int y, const float* j, ImageView<float> maps) {
    const std::size_t width = aligned_stride(g_.width);
    float* const planes[4] = {maps.row(y, 0), maps.row(y, 1), maps.row(y, 2), maps.row(y, 3)};
    if (role_.first) {
      for (float* plane : planes) std::fill_n(plane, g_.width, 0.0f);
    }
    k_.response_row({ws_.pairs.data(), pair_stride_, first_gradient_row_, j, j + width, j + 2 * width, planes[0],
                     planes[1], planes[2], planes[3], g_.width, g_.height, y, sigma_});
    if (role_.last) k_.clear_holes(in_.row(y), planes, g_.width);
  }

  // Step 1's column pass over `rows` at the `count` rows from y into out[0..count).
  void column_pass(Ring& rows, int y, int count, float* const* out) {
    for (int j = -radius_; j < radius_ + count; ++j) ws_.taps[j + radius_] = rows.row(g_.clamp_row(y + j));
    k_.smooth_columns(ws_.taps.data(), out, count, g_.width, w_.data(), radius_);
  }

  void produce_smoothed_to(int y) {
    while (next_smoothed_ <= y) {
      const int row = next_smoothed_;
      const int count = std::min(column_rows_, g_.height - row);
      produce_height_rows_to(std::min(g_.height - 1, row + count - 1 + radius_));
      float* out[max_column_outputs];
      for (int o = 0; o < count; ++o) out[o] = ws_.smoothed.row(row + o);
      column_pass(ws_.height_rows, row, count, out);
      next_smoothed_ += count;
    }
  }

  // Steps 2–3 up to the column pass: Sobel, the (gx, gy) pairs and the products smoothed along the row.
  void produce_gradients_to(int y) {
    const std::size_t padded_width = static_cast<std::size_t>(g_.width) + 2 * radius_;
    for (; next_gradient_ <= y; ++next_gradient_) {
      const int row = next_gradient_;
      produce_smoothed_to(std::min(g_.height - 1, row + 1));
      float* pairs = ws_.pairs.data() + static_cast<std::size_t>(row - first_gradient_row_) * pair_stride_;
      float* products[3];
      for (int p = 0; p < 3; ++p) products[p] = ws_.padded.data() + p * padded_width;
      k_.sobel_row(ws_.smoothed.row(g_.clamp_row(row - 1)), ws_.smoothed.row(row), ws_.smoothed.row(g_.clamp_row(row + 1)),
                   g_.width, {products[0] + radius_, products[1] + radius_, products[2] + radius_, pairs});
      if (row == g_.height - 1) std::copy_n(pairs, pair_stride_, pairs + pair_stride_);
      for (int p = 0; p < 3; ++p) {
        replicate_ends(products[p]);
        k_.smooth_row(products[p], ws_.product_rows[p].row(row), g_.width, w_.data(), radius_);
      }
    }
  }

  const RidgeKernels& k_;
  ConstImageView<float> in_;
  Geometry g_;
  const std::vector<float>& w_;
  int radius_;
  float sigma_;
  ScaleRole role_;
  int column_rows_;
  int y0_, y1_;
  StripWorkspace& ws_;
  int first_gradient_row_ = 0;
  int pair_stride_ = 0;
  int next_height_row_ = 0, next_smoothed_ = 0, next_gradient_ = 0;
};

}  // namespace

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int threads) {
  const RidgeKernels k = kernels_for_this_cpu();
  std::vector<std::vector<float>> weights;
  for (float sigma : sigmas) weights.push_back(gaussian_half_kernel(sigma));
  const int strips = std::max(1, std::min(threads, height.height / min_rows_per_strip));
#pragma omp parallel for num_threads(strips) schedule(static, 1) if (strips > 1)
  for (int s = 0; s < strips; ++s) {
    thread_local StripWorkspace ws;
    const int y0 = static_cast<int>(static_cast<long long>(height.height) * s / strips);
    const int y1 = static_cast<int>(static_cast<long long>(height.height) * (s + 1) / strips);
    for (std::size_t i = 0; i < sigmas.size(); ++i) {
      const ScaleRole role{i == 0, i + 1 == sigmas.size()};
      StripScale(k, height, weights[i], sigmas[i], role, y0, y1, ws).run(maps);
    }
  }
}

}  // namespace weft::simd
