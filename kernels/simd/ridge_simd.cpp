// The simd ridge-filter schedule: the image is cut into one horizontal strip per thread, and each strip is
// taken through the whole pyramid on its own (StripPyramid): it reduces the rows of each level that its
// rows depend on (step P), streams those of each level row by row through every step of every scale there
// (StripScale: rows of heights smoothed, columns smoothed, Sobel, products smoothed along rows, then down
// columns, response), each step keeping only the rows its successor still reads in a small ring, and merges
// each level's maps into the rows of the level below (step M), the coarsest first. Column passes make several
// rows at a time (8 with AVX-512, 4 otherwise), so that each ring row fetched from L2 serves all of them;
// ring rows start on cache lines. Nothing waits for another thread: a strip recomputes the rows of its
// neighbours that its own rows depend on (the halo: at each level 2r + 1 rows of the cheap first steps and
// r of the rest, and the coarse rows its merge and reductions read), keeping them in its own per-thread
// buffers, and the intermediate planes stay in the core's cache instead of streaming through memory (an
// omp barrier per level had cost a loaded machine whole scheduler slices). The output rows are cleared by
// the first scale (or written whole by the merge when level 0 has no scale) and their holes by the last step.
//
// Every output pixel is computed by the same operations whichever strip holds it, so the result does not
// depend on the thread count.
#include "ridge_simd.hpp"

#include <algorithm>
#include <string>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "weft/core/error.hpp"
#include "weft/core/gaussian_kernel.hpp"
#include "weft/reference/ridge.hpp"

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
      : k_(k),
        in_(height),
        g_{height.width, height.height},
        w_(w),
        radius_(static_cast<int>(w.size()) - 1),
        sigma_(sigma),
        role_(role),
        column_rows_(k.column_outputs),
        y0_(y0),
        y1_(y1),
        ws_(ws) {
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
      k_.sobel_row(ws_.smoothed.row(g_.clamp_row(row - 1)), ws_.smoothed.row(row),
                   ws_.smoothed.row(g_.clamp_row(row + 1)), g_.width,
                   {products[0] + radius_, products[1] + radius_, products[2] + radius_, pairs});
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

// One scale of a level: its smoothing weights and eq. (1)'s offset in that level's pixels.
struct LevelScale {
  std::vector<float> weights;
  float sigma;
};

// What every strip shares: the scales of each pyramid level (level 0 first).
struct Plan {
  std::vector<std::vector<LevelScale>> levels;
  int top() const { return static_cast<int>(levels.size()) - 1; }
};

Plan plan_of(const std::vector<float>& sigmas, int width, int height, int pyramid_levels) {
  Plan plan;
  for (float sigma : sigmas) {
    const int level = reference::ridge_level(sigma, width, height, pyramid_levels);
    if (level >= static_cast<int>(plan.levels.size())) plan.levels.resize(static_cast<std::size_t>(level) + 1);
    plan.levels[level].push_back(
        {gaussian_half_kernel(reference::ridge_smoothing_sigma(sigma, level)), sigma / static_cast<float>(1 << level)});
  }
  return plan;
}

// Rows [begin, end) of one level.
struct Rows {
  int begin;
  int end;
};

// Rows of heights beyond a strip's own that its scales at a level may read: a StripScale recomputes 2r + 1
// rows of the first steps and r of the others, and its column passes run up to 2·max_column_outputs ahead.
int height_halo(const std::vector<LevelScale>& scales) {
  int radius = 0;
  for (const LevelScale& s : scales) radius = std::max(radius, static_cast<int>(s.weights.size()) - 1);
  return 2 * radius + 2 + 2 * max_column_outputs;
}

void ensure_size(Image<float>& image, int width, int height, int planes) {
  if (image.width() != width || image.height() != height || image.planes() != planes) {
    image = Image<float>(width, height, planes);
  }
}

// One thread's pyramid: the rows of each level above 0 that its strip needs, in images of the level's size
// (rows outside the strip's reach are never written nor read). Kept per thread, like StripWorkspace.
struct PyramidWorkspace {
  std::vector<Image<float>> heights;  // [level], level ≥ 1
  std::vector<Image<float>> maps;     // [level], level ≥ 1
  Image<float> rows;                  // step P's row pass over the finer level, even pixels kept
  std::vector<float> padded, smoothed, column, scratch;
};

// One strip through every level: the reductions its rows need (step P), each level's scales over the rows
// that the level below reads (steps 1–6), merged from the coarsest down (step M). It depends on no other
// strip, and each pixel it writes is computed as every other strip would compute it.
class StripPyramid {
 public:
  StripPyramid(const RidgeKernels& k, ConstImageView<float> height, const Plan& plan, StripWorkspace& strip,
               PyramidWorkspace& ws)
      : k_(k), height_(height), plan_(plan), strip_(strip), ws_(ws) {
    const std::size_t levels = plan.levels.size();
    ws_.heights.resize(levels);
    ws_.maps.resize(levels);
    for (int level = 1; level <= plan.top(); ++level) {
      const int w = reference::ridge_level_size(height.width, level),
                h = reference::ridge_level_size(height.height, level);
      ensure_size(ws_.heights[level], w, h, 1);
      ensure_size(ws_.maps[level], w, h, 4);
    }
  }

  void run(ImageView<float> maps, int y0, int y1) {
    const int top = plan_.top();
    // The maps rows of each level: those the level below merges from (rows j − 1 to j + 2 of its rows' j = y / 2).
    std::vector<Rows> map_rows{{y0, y1}};
    for (int level = 1; level <= top; ++level) {
      const Rows below = map_rows.back();
      map_rows.push_back(
          {std::max(0, below.begin / 2 - 1), std::min(level_view(level).height, (below.end - 1) / 2 + 3)});
    }
    // The heights rows of each level: its scales' reach around its maps rows, and what the level above
    // reduces from (rows 2j − 2 to 2j + 2 of each of its rows j).
    std::vector<Rows> height_rows(map_rows.size());
    for (int level = top; level >= 1; --level) {
      const int halo = height_halo(plan_.levels[level]);
      Rows need{map_rows[level].begin - halo, map_rows[level].end + halo};
      if (level < top) {
        need.begin = std::min(need.begin, 2 * height_rows[level + 1].begin - 2);
        need.end = std::max(need.end, 2 * height_rows[level + 1].end + 1);
      }
      height_rows[level] = {std::max(0, need.begin), std::min(level_view(level).height, need.end)};
    }
    for (int level = 1; level <= top; ++level) reduce(level, height_rows[level]);
    for (int level = top; level >= 0; --level) {
      const ImageView<float> out = level > 0 ? ws_.maps[level].view() : maps;
      scales(level, out, map_rows[level]);
      if (level < top) merge(ws_.maps[level + 1].view(), out, map_rows[level], level == 0, plan_.levels[level].empty());
    }
  }

 private:
  ConstImageView<float> level_view(int level) const { return level > 0 ? ws_.heights[level].view() : height_; }

  // Steps 1–6 of the level's scales over `rows` of `out`; at level 0 without coarser levels the last scale
  // clears the holes. A level without scales is left to the merge (the top one always has some).
  void scales(int level, ImageView<float> out, Rows rows) {
    const std::vector<LevelScale>& scales = plan_.levels[level];
    if (scales.empty() && level == plan_.top()) {
      for (int y = rows.begin; y < rows.end; ++y) {
        for (int p = 0; p < 4; ++p) std::fill_n(out.row(y, p), out.width, 0.0f);
      }
    }
    const bool clear_holes = level == 0 && plan_.top() == 0;
    for (std::size_t i = 0; i < scales.size(); ++i) {
      const ScaleRole role{i == 0, clear_holes && i + 1 == scales.size()};
      StripScale(k_, level_view(level), scales[i].weights, scales[i].sigma, role, rows.begin, rows.end, strip_)
          .run(out);
    }
  }

  // Step P: `rows` of the level's heights from the level below (the input's holes taken as 0). The row
  // pass runs at every pixel and keeps the even ones; the column pass makes the even rows.
  void reduce(int level, Rows rows) {
    const std::vector<float>& w = reference::ridge_pyramid_weights;
    const int radius = static_cast<int>(w.size()) - 1;
    const ConstImageView<float> in = level_view(level - 1);
    const ImageView<float> out = ws_.heights[level].view();
    ensure_size(ws_.rows, out.width, in.height, 1);
    ws_.padded.resize(static_cast<std::size_t>(in.width) + 2 * radius);
    ws_.smoothed.resize(in.width);
    const int first = std::max(0, 2 * rows.begin - radius), last = std::min(in.height - 1, 2 * (rows.end - 1) + radius);
    for (int y = first; y <= last; ++y) {
      float* padded = ws_.padded.data();
      k_.holes_to_zero(in.row(y), padded + radius, in.width);
      std::fill_n(padded, radius, padded[radius]);
      std::fill_n(padded + radius + in.width, radius, padded[radius + in.width - 1]);
      k_.smooth_row(padded, ws_.smoothed.data(), in.width, w.data(), radius);
      float* kept = ws_.rows.view().row(y);
      for (int x = 0; x < out.width; ++x) kept[x] = ws_.smoothed[2 * static_cast<std::size_t>(x)];
    }
    for (int y = rows.begin; y < rows.end; ++y) {
      const float* taps[5];
      for (int j = 0; j <= 2 * radius; ++j)
        taps[j] = ws_.rows.view().row(std::clamp(2 * y - radius + j, 0, in.height - 1));
      float* const row = out.row(y);
      k_.smooth_columns(taps, &row, 1, out.width, w.data(), radius);
    }
  }

  // Step M of the coarser level's complete maps into `rows` of `fine` (`fresh`: not yet written); at level 0
  // the input's holes are cleared afterwards (the levels above have none).
  void merge(ConstImageView<float> coarse, ImageView<float> fine, Rows rows, bool clear_holes, bool fresh) {
    ws_.column.resize(static_cast<std::size_t>(coarse.width) + 3);
    ws_.scratch.resize(5 * static_cast<std::size_t>(merge_scratch_floats(coarse.width)));
    float* const column = ws_.column.data() + 1;
    for (int y = rows.begin; y < rows.end; ++y) {
      const int j = y / 2;
      if (y % 2 == 0) {
        std::copy_n(coarse.row(j, 0), coarse.width, column);
      } else {
        const float* taps[4];
        for (int t = 0; t < 4; ++t) taps[t] = coarse.row(std::clamp(j - 1 + t, 0, coarse.height - 1), 0);
        k_.merge_columns(taps, column, coarse.width);
      }
      column[-1] = column[0];
      column[coarse.width] = column[coarse.width + 1] = column[coarse.width - 1];
      float* const planes[4] = {fine.row(y, 0), fine.row(y, 1), fine.row(y, 2), fine.row(y, 3)};
      k_.merge_row({column, coarse.row(j, 0), coarse.row(j, 1), coarse.row(j, 2), coarse.row(j, 3), coarse.width,
                    ws_.scratch.data(), planes, fine.width, fresh});
      if (clear_holes) k_.clear_holes(height_.row(y), planes, fine.width);
    }
  }

  const RidgeKernels& k_;
  ConstImageView<float> height_;
  const Plan& plan_;
  StripWorkspace& strip_;
  PyramidWorkspace& ws_;
};

}  // namespace

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels,
           int threads) {
  const RidgeKernels k = kernels_for_this_cpu();
  const Plan plan = plan_of(sigmas, height.width, height.height, pyramid_levels);
  const int strips = std::max(1, std::min(threads, height.height / min_rows_per_strip));
#pragma omp parallel for num_threads(strips) schedule(static, 1) if (strips > 1)
  for (int s = 0; s < strips; ++s) {
    thread_local StripWorkspace strip;
    thread_local PyramidWorkspace pyramid;
    const int y0 = static_cast<int>(static_cast<long long>(height.height) * s / strips);
    const int y1 = static_cast<int>(static_cast<long long>(height.height) * (s + 1) / strips);
    StripPyramid(k, height, plan, strip, pyramid).run(maps, y0, y1);
  }
}

}  // namespace weft::simd
