// The simd ridge-filter schedule: whole-plane passes (smooth rows, smooth columns, Sobel, smooth the three
// products, response), each pass's rows shared among the threads of one parallel region.
//
// Every output pixel is computed by the same operations whichever thread takes its row, so the result does
// not depend on the thread count.
#include "ridge_simd.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "weft/core/error.hpp"
#include "weft/core/gaussian_kernel.hpp"

namespace weft::simd {
namespace {

RidgeKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::ridge_kernels, avx2::ridge_kernels, avx512::ridge_kernels);
}

// Fewer rows than this per thread and waking a thread costs more than it saves.
constexpr int min_rows_per_thread = 16;

// The planes one call works in, kept per thread of the caller so that repeated calls (a camera stream)
// neither allocate nor fault in fresh pages.
struct Workspace {
  std::vector<float> height;    // NaN replaced by 0
  std::vector<float> rows;      // step 1's row pass, up to three planes
  std::vector<float> smoothed;  // S
  std::vector<float> gx, gy;
  std::vector<float> products;  // gx·gx, gx·gy, gy·gy
  std::vector<float> structure; // J: the smoothed products

  void resize(std::size_t pixels) {
    for (std::vector<float>* p : {&height, &smoothed, &gx, &gy}) p->resize(pixels);
    for (std::vector<float>* p : {&rows, &products, &structure}) p->resize(3 * pixels);
  }
};

struct Geometry {
  int width;
  int height;
  std::size_t pixels() const { return static_cast<std::size_t>(width) * height; }
};

// Step 1 along the rows of `planes` stacked planes (rows are independent, so planes need no distinction).
void smooth_rows(const RidgeKernels& k, const float* in, float* out, Geometry g, int planes, const std::vector<float>& w) {
  const int radius = static_cast<int>(w.size()) - 1;
  thread_local std::vector<float> padded;
  padded.resize(static_cast<std::size_t>(g.width) + 2 * radius);
#pragma omp for schedule(static)
  for (int y = 0; y < g.height * planes; ++y) {
    const float* row = in + static_cast<std::size_t>(y) * g.width;
    std::fill_n(padded.begin(), radius, row[0]);
    std::copy_n(row, g.width, padded.begin() + radius);
    std::fill_n(padded.begin() + radius + g.width, radius, row[g.width - 1]);
    k.smooth_row(padded.data(), out + static_cast<std::size_t>(y) * g.width, g.width, w.data(), radius);
  }
}

// Step 1 down the columns of each plane, rows outside a plane clamped to its first or last.
void smooth_columns(const RidgeKernels& k, const float* in, float* out, Geometry g, int planes,
                    const std::vector<float>& w) {
  const int radius = static_cast<int>(w.size()) - 1;
  thread_local std::vector<const float*> rows;
  rows.resize(2 * static_cast<std::size_t>(radius) + 1);
#pragma omp for schedule(static)
  for (int py = 0; py < g.height * planes; ++py) {
    const int plane = py / g.height, y = py % g.height;
    const float* base = in + plane * g.pixels();
    for (int j = -radius; j <= radius; ++j) {
      rows[j + radius] = base + static_cast<std::size_t>(std::clamp(y + j, 0, g.height - 1)) * g.width;
    }
    k.smooth_column(rows.data(), out + static_cast<std::size_t>(py) * g.width, g.width, w.data(), radius);
  }
}

void sobel(const RidgeKernels& k, Workspace& ws, Geometry g) {
  const std::size_t n = g.pixels();
#pragma omp for schedule(static)
  for (int y = 0; y < g.height; ++y) {
    const auto row = [&](int r) { return ws.smoothed.data() + static_cast<std::size_t>(std::clamp(r, 0, g.height - 1)) * g.width; };
    const std::size_t at = static_cast<std::size_t>(y) * g.width;
    k.sobel_row(row(y - 1), row(y), row(y + 1), g.width, ws.gx.data() + at, ws.gy.data() + at,
                ws.products.data() + at, ws.products.data() + n + at, ws.products.data() + 2 * n + at);
  }
}

void responses(const RidgeKernels& k, const Workspace& ws, Geometry g, float sigma, ImageView<float> maps) {
  const std::size_t n = g.pixels();
#pragma omp for schedule(static)
  for (int y = 0; y < g.height; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * g.width;
    k.response_row({ws.gx.data(), ws.gy.data(), ws.structure.data() + at, ws.structure.data() + n + at,
                    ws.structure.data() + 2 * n + at, maps.row(y, 0), maps.row(y, 1), maps.row(y, 2), maps.row(y, 3),
                    g.width, g.height, y, sigma});
  }
}

void prepare(ConstImageView<float> height, ImageView<float> maps, Workspace& ws) {
#pragma omp for schedule(static)
  for (int y = 0; y < height.height; ++y) {
    const float* in = height.row(y);
    float* out = ws.height.data() + static_cast<std::size_t>(y) * height.width;
    for (int x = 0; x < height.width; ++x) out[x] = std::isnan(in[x]) ? 0.0f : in[x];
    for (int p = 0; p < 4; ++p) std::fill_n(maps.row(y, p), height.width, 0.0f);
  }
}

void clear_holes(ConstImageView<float> height, ImageView<float> maps) {
#pragma omp for schedule(static)
  for (int y = 0; y < height.height; ++y) {
    const float* in = height.row(y);
    for (int x = 0; x < height.width; ++x) {
      if (!std::isnan(in[x])) continue;
      for (int p = 0; p < 4; ++p) maps.at(x, y, p) = 0.0f;
    }
  }
}

}  // namespace

void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int threads) {
  const RidgeKernels k = kernels_for_this_cpu();
  const Geometry g{height.width, height.height};
  thread_local Workspace ws;
  ws.resize(g.pixels());
  std::vector<std::vector<float>> weights;
  for (float sigma : sigmas) weights.push_back(gaussian_half_kernel(sigma));
  const int used = std::max(1, std::min(threads, g.height / min_rows_per_thread));
  Workspace& shared = ws;  // thread_local names the caller's; the team works in it
#pragma omp parallel num_threads(used) if (used > 1)
  {
    prepare(height, maps, shared);
    for (std::size_t s = 0; s < sigmas.size(); ++s) {
      smooth_rows(k, shared.height.data(), shared.rows.data(), g, 1, weights[s]);
      smooth_columns(k, shared.rows.data(), shared.smoothed.data(), g, 1, weights[s]);
      sobel(k, shared, g);
      smooth_rows(k, shared.products.data(), shared.rows.data(), g, 3, weights[s]);
      smooth_columns(k, shared.rows.data(), shared.structure.data(), g, 3, weights[s]);
      responses(k, shared, g, sigmas[s], maps);
    }
    clear_holes(height, maps);
  }
}

}  // namespace weft::simd
