// The simd normals' schedule: window sides from per-row edge distances, then bands of rows, each with its own
// weft::integral tables, shared among threads. A band's decomposition depends only on the image height, so
// the result does not depend on the thread count.
#include "normals_simd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../src/normals_frame.hpp"
#include "weft/core/error.hpp"
#include "weft/kernels/integral.hpp"

namespace weft::simd {
namespace {

// Output rows per band: the band's planes and tables (≈ 2 MB for 640 columns) stay in L2.
constexpr int band_rows = 16;
constexpr std::int32_t axis_step = normals::chamfer_axis_step;
constexpr std::int32_t diagonal_extra = 4;

NormalRowKernels kernels_for_this_cpu() {
  return kernels_for_target(sse4_2::normal_row_kernels, avx2::normal_row_kernels, avx512::normal_row_kernels);
}

// PCL's jump test, in the reference's float order.
bool depth_jump(float z, float z_neighbour, float factor) {
  if (!std::isfinite(z) || !std::isfinite(z_neighbour)) return true;
  return std::fabs(z - z_neighbour) > factor * (std::fabs(z) + 1.0f) * 2.0f;
}

// Step 1 for row v, as a per-pixel test (the pairs the reference marks, seen from each of their pixels), then
// the distance in pixels along the row to the nearest edge (`none` when the row has none).
void row_edge_distances(const Image<float>& z, float factor, int v, int none, int* h) {
  const int w = z.width();
  const float* row = z.view().row(v);
  const float* up = v > 0 ? z.view().row(v - 1) : nullptr;
  const float* down = v + 1 < z.height() ? z.view().row(v + 1) : nullptr;
  for (int u = 0; u < w; ++u) {
    const bool edge = !std::isfinite(row[u]) || (u + 1 < w && depth_jump(row[u], row[u + 1], factor)) ||
                      (u > 0 && depth_jump(row[u - 1], row[u], factor)) ||
                      (down != nullptr && depth_jump(row[u], down[u], factor)) ||
                      (up != nullptr && depth_jump(up[u], row[u], factor));
    h[u] = edge ? 0 : none;
  }
  for (int u = 1; u < w; ++u) h[u] = std::min(h[u], h[u - 1] + 1);
  for (int u = w - 2; u >= 0; --u) h[u] = std::min(h[u], h[u + 1] + 1);
}

// The largest side in rows [v0, v1) of `sides`.
int largest_side(const Image<std::int32_t>& sides, int v0, int v1) {
  int best = 0;
  for (int v = v0; v < v1; ++v) {
    const std::int32_t* row = sides.view().row(v);
    best = std::max(best, *std::max_element(row, row + sides.width()));
  }
  return best;
}

// Per-thread scratch: a band's float planes and their integral tables.
struct BandBuffers {
  Image<float> planes;
  Image<double> tables;
};

// Covariance planes of image rows [r0, r1), centred and scaled by normals::plane_frame.
void fill_covariance_planes(const OrganizedCloud& c, int r0, int r1, ImageView<float> planes) {
  const normals::PlaneFrame frame = normals::plane_frame(c, r0, r1);
  const double* ref = frame.reference;
  const double scale = frame.scale;
  for (int v = r0; v < r1; ++v) {
    float* row[normals::covariance_planes];
    for (int k = 0; k < normals::covariance_planes; ++k) row[k] = planes.row(v - r0, k);
    for (int u = 0; u < c.width(); ++u) {
      const bool ok = c.valid(u, v);
      const float d[3] = {ok ? static_cast<float>((c.x.at(u, v) - ref[0]) * scale) : 0.0f,
                          ok ? static_cast<float>((c.y.at(u, v) - ref[1]) * scale) : 0.0f,
                          ok ? static_cast<float>((c.z.at(u, v) - ref[2]) * scale) : 0.0f};
      for (int k = 0; k < 3; ++k) row[k][u] = d[k];
      for (int k = 0; k < 6; ++k) {
        const normals::SplitProduct p =
            normals::split_product(d[normals::product_terms[k][0]], d[normals::product_terms[k][1]]);
        row[3 + k][u] = p.high;
        row[9 + k][u] = p.low;
      }
    }
  }
}

// Halved central differences (halved so that they cannot overflow float); 0 where one is undefined (the
// image rim, a missing neighbour), which no window of the gradient method ever covers.
float half_difference(float after, float before) {
  const float d = 0.5f * after - 0.5f * before;
  return std::isfinite(d) ? d : 0.0f;
}

void fill_gradient_planes(const OrganizedCloud& c, int r0, int r1, ImageView<float> planes) {
  const Image<float>* coords[3] = {&c.x, &c.y, &c.z};
  const int w = c.width();
  const int h = c.height();
  for (int v = r0; v < r1; ++v) {
    for (int k = 0; k < 3; ++k) {
      const ConstImageView<float> p = coords[k]->view();
      float* gx = planes.row(v - r0, k);
      float* gy = planes.row(v - r0, 3 + k);
      for (int u = 0; u < w; ++u) {
        const bool inner_u = u > 0 && u + 1 < w;
        const bool inner_v = v > 0 && v + 1 < h;
        gx[u] = inner_u ? half_difference(p.at(u + 1, v), p.at(u - 1, v)) : 0.0f;
        gy[u] = inner_v ? half_difference(p.at(u, v + 1), p.at(u, v - 1)) : 0.0f;
      }
    }
  }
}

void fill_none(ImageView<float> out, int v0, int v1) {
  for (int p = 0; p < out.planes; ++p) {
    for (int v = v0; v < v1; ++v) std::fill_n(out.row(v, p), out.width, std::numeric_limits<float>::quiet_NaN());
  }
}

void run_band(const NormalRowKernels& k, const OrganizedCloud& cloud, const normals::NormalParams& params,
              const Image<std::int32_t>& sides, int v0, int v1, BandBuffers& buffers, ImageView<float> out) {
  const int reach = largest_side(sides, v0, v1);
  if (reach == 0) return fill_none(out, v0, v1);
  const bool covariance = params.method == normals::Method::covariance;
  const int r0 = std::max(0, v0 - reach / 2);
  const int r1 = std::min(cloud.height(), v1 + reach / 2 + 1);
  const int plane_count = covariance ? normals::covariance_planes : 6;
  const int w = cloud.width();
  if (buffers.planes.planes() != plane_count || buffers.planes.width() != w || buffers.planes.height() < r1 - r0) {
    buffers.planes = Image<float>(w, band_rows + reach + 1, plane_count);
    buffers.tables = Image<double>(w + 1, band_rows + reach + 2, plane_count);
  }
  ImageView<float> planes = buffers.planes.view();
  planes.height = r1 - r0;
  ImageView<double> tables = buffers.tables.view();
  tables.height = r1 - r0 + 1;
  if (covariance) {
    fill_covariance_planes(cloud, r0, r1, planes);
  } else {
    fill_gradient_planes(cloud, r0, r1, planes);
  }
  integral::compute(ConstImageView<float>(planes), tables, ExecutionContext{Backend::simd, 1, false});
  for (int v = v0; v < v1; ++v) {
    NormalRowJob job;
    job.table = tables.data;
    job.row_stride = tables.row_stride;
    job.plane_stride = tables.plane_stride;
    job.first_row = r0;
    job.v = v;
    job.width = w;
    job.sides = sides.view().row(v);
    job.x = cloud.x.view().row(v);
    job.y = cloud.y.view().row(v);
    job.z = cloud.z.view().row(v);
    for (int p = 0; p < normals::normal_planes; ++p) job.out[p] = out.row(v, p);
    (covariance ? k.covariance_row : k.gradient_row)(job);
  }
}

}  // namespace

// Chamfer distance without its sequential passes (step 2): the cheapest path from p to an edge pixel e at
// offset (a, b) costs 10·max(|a|,|b|) + 4·min(|a|,|b|) tenths, which grows with |a| for a fixed row, so only
// the nearest edge of each row matters, and rows as far as the largest side cannot shrink a window.
Image<std::int32_t> normal_window_sides(const OrganizedCloud& cloud, const normals::NormalParams& params, int threads) {
  const int w = cloud.width();
  const int h = cloud.height();
  const int none = w + h;
  std::vector<int> row_distance(static_cast<std::size_t>(w) * h);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int v = 0; v < h; ++v) {
    row_edge_distances(cloud.z, params.max_depth_change_factor, v, none, row_distance.data() + std::size_t(v) * w);
  }
  // Rows |b| ≥ the largest side cost ≥ 10·side tenths, which can no longer shrink any window.
  const int reach = normals::largest_cap_side(cloud, params);
  Image<std::int32_t> sides(w, h);
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::int32_t> distance(static_cast<std::size_t>(w));
#pragma omp for schedule(static)
    for (int v = 0; v < h; ++v) {
      std::fill(distance.begin(), distance.end(), axis_step * none);
      for (int b = std::max(0, v - reach); b <= std::min(h - 1, v + reach); ++b) {
        const int* hr = row_distance.data() + std::size_t(b) * w;
        const std::int32_t dv = std::abs(b - v);
        // Branch-free so it vectorizes: a row without an edge (a = none) costs ≥ 10·none, the initial value.
        for (int u = 0; u < w; ++u) {
          const std::int32_t a = hr[u];
          const std::int32_t cost = axis_step * std::max(a, dv) + diagonal_extra * std::min(a, dv);
          distance[u] = std::min(distance[u], cost);
        }
      }
      for (int u = 0; u < w; ++u)
        sides.at(u, v) = normals::window_side(cloud.z.at(u, v), distance[u], params, u, v, w, h);
    }
  }
  return sides;
}

void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out, int threads) {
  const NormalRowKernels k = kernels_for_this_cpu();
  const Image<std::int32_t> sides = normal_window_sides(cloud, params, threads);
  const int bands = (cloud.height() + band_rows - 1) / band_rows;
#pragma omp parallel num_threads(std::max(1, std::min(threads, bands)))
  {
    // Kept per thread across calls: allocating (and zero-filling) 3 MB of planes and tables per call showed
    // up in profiles of a 640x480 frame.
    thread_local BandBuffers buffers;
#pragma omp for schedule(dynamic)
    for (int b = 0; b < bands; ++b) {
      const int v0 = b * band_rows;
      run_band(k, cloud, params, sides, v0, std::min(cloud.height(), v0 + band_rows), buffers, out);
    }
  }
}

}  // namespace weft::simd
