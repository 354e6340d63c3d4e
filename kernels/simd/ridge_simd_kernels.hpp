// Ridge-filter row kernels, written once and compiled per SIMD target (see cmake/WeftSimd.cmake), each into
// its own namespace. Every lane performs exactly the float operations of the spec in the spec's order
// (compiled with -ffp-contract=off), and tails run the same operations on scalars, so the output is the
// reference's to the bit.
#pragma once

#include "simd_kernels_prologue.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ridge_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Batch = xsimd::batch<float, WEFT_SIMD_ARCH>;
using IntBatch = xsimd::batch<std::int32_t, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Batch::size);

// Loads of a scalar or of a vector of consecutive pixels, and the spec's comparisons (as the reference
// writes them: v > 0 ? v : 0 and b < a ? b : a).
float load(const float* p, float) { return *p; }
Batch load(const float* p, Batch) { return Batch::load_unaligned(p); }
Batch pos(Batch v) { return xsimd::select(v > Batch(0.0f), v, Batch(0.0f)); }
Batch smaller(Batch a, Batch b) { return xsimd::select(b < a, b, a); }

template <class V>
V tap_sum_row(const float* centre, const float* w, int radius) {
  V sum = V(w[0]) * load(centre, V{});
  for (int k = 1; k <= radius; ++k) sum = sum + V(w[k]) * (load(centre - k, V{}) + load(centre + k, V{}));
  return sum;
}

void smooth_row(const float* padded, float* out, int width, const float* w, int radius) {
  const float* in = padded + radius;
  int x = 0;
  for (; x + lanes <= width; x += lanes) tap_sum_row<Batch>(in + x, w, radius).store_unaligned(out + x);
  for (; x < width; ++x) out[x] = tap_sum_row<float>(in + x, w, radius);
}

template <class V>
V tap_sum_column(const float* const* rows, int x, const float* w, int radius) {
  V sum = V(w[0]) * load(rows[radius] + x, V{});
  for (int k = 1; k <= radius; ++k) {
    sum = sum + V(w[k]) * (load(rows[radius - k] + x, V{}) + load(rows[radius + k] + x, V{}));
  }
  return sum;
}

void smooth_column(const float* const* rows, float* out, int width, const float* w, int radius) {
  int x = 0;
  for (; x + lanes <= width; x += lanes) tap_sum_column<Batch>(rows, x, w, radius).store_unaligned(out + x);
  for (; x < width; ++x) out[x] = tap_sum_column<float>(rows, x, w, radius);
}

// Steps 2–3 at pixels whose x − 1 and x + 1 are `west` and `east` (clamped by the caller at the borders).
template <class V>
void sobel_at(const float* above, const float* row, const float* below, int west, int x, int east, float* gx,
              float* gy, float* gxx, float* gxy, float* gyy) {
  const V aw = load(above + west, V{}), ac = load(above + x, V{}), ae = load(above + east, V{});
  const V rw = load(row + west, V{}), re = load(row + east, V{});
  const V bw = load(below + west, V{}), bc = load(below + x, V{}), be = load(below + east, V{});
  const V sx = ((ae - aw) + V(2.0f) * (re - rw)) + (be - bw);
  const V sy = ((bw - aw) + V(2.0f) * (bc - ac)) + (be - ae);
  const V dx = sx * V(0.125f), dy = sy * V(0.125f);
  const auto store = [x](float* p, V v) {
    if constexpr (std::is_same_v<V, float>) p[x] = v;
    else v.store_unaligned(p + x);
  };
  store(gx, dx);
  store(gy, dy);
  store(gxx, dx * dx);
  store(gxy, dx * dy);
  store(gyy, dy * dy);
}

void sobel_row(const float* above, const float* row, const float* below, int width, float* gx, float* gy,
               float* gxx, float* gxy, float* gyy) {
  sobel_at<float>(above, row, below, 0, 0, std::min(1, width - 1), gx, gy, gxx, gxy, gyy);
  int x = 1;
  for (; x + lanes <= width - 1; x += lanes) sobel_at<Batch>(above, row, below, x - 1, x, x + 1, gx, gy, gxx, gxy, gyy);
  for (; x < width; ++x) {
    sobel_at<float>(above, row, below, x - 1, x, std::min(x + 1, width - 1), gx, gy, gxx, gxy, gyy);
  }
}

// Lanes of `plane` at `index`: the ISA's gather instruction where it has one (xsimd 8 emulates AVX-512's
// with scalar loads, which profiled as the filter's largest cost).
Batch gather(const float* plane, IntBatch index) {
#if defined(__AVX512F__)
  return _mm512_i32gather_ps(index, plane, 4);
#elif defined(__AVX2__)
  return _mm256_i32gather_ps(plane, index, 4);
#else
  return Batch::gather(plane, index);
#endif
}

struct Slopes {
  Batch gx, gy;
};

// Step 5's bilinear samples of both gradient planes at positions already clamped into the image.
Slopes bilinear(const float* gx, const float* gy, Batch px, Batch py, int width, int height) {
  const Batch fx = xsimd::floor(px), fy = xsimd::floor(py);
  const IntBatch x0 = xsimd::batch_cast<std::int32_t>(fx), y0 = xsimd::batch_cast<std::int32_t>(fy);
  const IntBatch x1 = xsimd::min(x0 + IntBatch(1), IntBatch(width - 1));
  const IntBatch y1 = xsimd::min(y0 + IntBatch(1), IntBatch(height - 1));
  const Batch tx = px - fx, ty = py - fy;
  const IntBatch r0 = y0 * IntBatch(width), r1 = y1 * IntBatch(width);
  const IntBatch i00 = r0 + x0, i10 = r0 + x1, i01 = r1 + x0, i11 = r1 + x1;
  const auto sample = [&](const float* plane) {
    const Batch v00 = gather(plane, i00), v10 = gather(plane, i10), v01 = gather(plane, i01), v11 = gather(plane, i11);
    const Batch a = v00 + tx * (v10 - v00);
    const Batch b = v01 + tx * (v11 - v01);
    return a + ty * (b - a);
  };
  return {sample(gx), sample(gy)};
}

// Steps 4–6 for the `lanes` pixels starting at x; `j*` and the map pointers address those pixels.
void response_lanes(const RidgeResponseRow& r, int x, const float* jxx, const float* jxy, const float* jyy,
                    float* response, float* normal_x, float* normal_y, float* sigma_out) {
  const Batch d = Batch::load_unaligned(jxx) - Batch::load_unaligned(jyy);
  const Batch e = Batch(2.0f) * Batch::load_unaligned(jxy);
  const Batch q = xsimd::sqrt(d * d + e * e);
  const Batch c2 = xsimd::select(q > Batch(0.0f), d / q, Batch(1.0f));
  const Batch nx = xsimd::sqrt(pos((Batch(1.0f) + c2) * Batch(0.5f)));
  const Batch m = xsimd::sqrt(pos((Batch(1.0f) - c2) * Batch(0.5f)));
  // −m by a multiply: xsimd 8's AVX-512 negation is 0 − m, which turns −0 into +0 (the reference's −m flips
  // the sign bit).
  const Batch ny = xsimd::select(e < Batch(0.0f), Batch(-1.0f) * m, m);

  alignas(64) float offsets[lanes];
  for (int l = 0; l < lanes; ++l) offsets[l] = static_cast<float>(x + l);
  const Batch xs = Batch::load_aligned(offsets), ys(static_cast<float>(r.y));
  const Batch sigma(r.sigma);
  const Batch ox = sigma * nx, oy = sigma * ny;
  const Batch max_x(static_cast<float>(r.width - 1)), max_y(static_cast<float>(r.height - 1));
  const Batch xl = smaller(pos(xs - ox), max_x), yl = smaller(pos(ys - oy), max_y);
  const Batch xr = smaller(pos(xs + ox), max_x), yr = smaller(pos(ys + oy), max_y);
  const Slopes left = bilinear(r.gx, r.gy, xl, yl, r.width, r.height);
  const Slopes right = bilinear(r.gx, r.gy, xr, yr, r.width, r.height);
  const Batch sl = left.gx * nx + left.gy * ny;
  const Batch sr = right.gx * nx + right.gy * ny;
  const Batch value = sigma * smaller(pos(sl), pos(Batch(-1.0f) * sr));

  const Batch best = Batch::load_unaligned(response);
  const auto better = value > best;
  xsimd::select(better, value, best).store_unaligned(response);
  xsimd::select(better, nx, Batch::load_unaligned(normal_x)).store_unaligned(normal_x);
  xsimd::select(better, ny, Batch::load_unaligned(normal_y)).store_unaligned(normal_y);
  xsimd::select(better, sigma, Batch::load_unaligned(sigma_out)).store_unaligned(sigma_out);
}

void response_row(const RidgeResponseRow& r) {
  int x = 0;
  for (; x + lanes <= r.width; x += lanes) {
    response_lanes(r, x, r.jxx + x, r.jxy + x, r.jyy + x, r.response + x, r.normal_x + x, r.normal_y + x,
                   r.sigma_out + x);
  }
  if (x == r.width) return;
  // The tail: the same lanes on copies, lanes past the row repeating its last pixel, only real ones kept.
  alignas(64) float buffers[7][lanes];
  const int count = r.width - x;
  const float* sources[7] = {r.jxx, r.jxy, r.jyy, r.response, r.normal_x, r.normal_y, r.sigma_out};
  for (int b = 0; b < 7; ++b) {
    for (int l = 0; l < lanes; ++l) buffers[b][l] = sources[b][x + std::min(l, count - 1)];
  }
  response_lanes(r, x, buffers[0], buffers[1], buffers[2], buffers[3], buffers[4], buffers[5], buffers[6]);
  float* targets[4] = {r.response, r.normal_x, r.normal_y, r.sigma_out};
  for (int b = 0; b < 4; ++b) std::copy_n(buffers[3 + b], count, targets[b] + x);
}

}  // namespace

RidgeKernels ridge_kernels() { return {&smooth_row, &smooth_column, &sobel_row, &response_row}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
