// Ridge-filter row kernels, written once and compiled per SIMD target (see cmake/WeftSimd.cmake), each into
// its own namespace. Every lane performs exactly the float operations of the spec in the spec's order
// (compiled with -ffp-contract=off), and tails run the same code on scalars, so the output is the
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
static_assert(lanes % 4 == 0, "the bilinear loads fill whole 128-bit lanes");

// Loads, stores and selects of a scalar or of a vector of consecutive pixels, and the spec's comparisons
// (as the reference writes them: v > 0 ? v : 0 and b < a ? b : a).
float load(const float* p, float) { return *p; }
Batch load(const float* p, Batch) { return Batch::load_unaligned(p); }
void store(float* p, float v) { *p = v; }
void store(float* p, Batch v) { v.store_unaligned(p); }
bool is_nan(float v) { return std::isnan(v); }
auto is_nan(Batch v) { return xsimd::isnan(v); }
bool any(bool c) { return c; }
bool any(xsimd::batch_bool<float, WEFT_SIMD_ARCH> c) { return xsimd::any(c); }
float choose(bool c, float a, float b) { return c ? a : b; }
Batch choose(xsimd::batch_bool<float, WEFT_SIMD_ARCH> c, Batch a, Batch b) { return xsimd::select(c, a, b); }
Batch pos(Batch v) { return xsimd::select(v > Batch(0.0f), v, Batch(0.0f)); }
Batch smaller(Batch a, Batch b) { return xsimd::select(b < a, b, a); }

// Step 0 at the pixels from x: out = in, or 0 where in is NaN.
template <class V>
void hole_to_zero_at(const float* in, float* out, int x) {
  const V v = load(in + x, V{});
  store(out + x, choose(is_nan(v), V(0.0f), v));
}

void holes_to_zero(const float* in, float* out, int width) {
  int x = 0;
  for (; x + lanes <= width; x += lanes) hole_to_zero_at<Batch>(in, out, x);
  for (; x < width; ++x) hole_to_zero_at<float>(in, out, x);
}

// Zeroes the four output planes at the pixels from x where the height is NaN.
template <class V>
void clear_holes_at(const float* height, float* const* planes, int x) {
  const auto hole = is_nan(load(height + x, V{}));
  if (!any(hole)) return;
  for (int p = 0; p < 4; ++p) store(planes[p] + x, choose(hole, V(0.0f), load(planes[p] + x, V{})));
}

void clear_holes(const float* height, float* const* planes, int width) {
  int x = 0;
  for (; x + lanes <= width; x += lanes) clear_holes_at<Batch>(height, planes, x);
  for (; x < width; ++x) clear_holes_at<float>(height, planes, x);
}

template <class V>
V tap_sum_row(const float* centre, const float* w, int radius) {
  V sum = V(w[0]) * load(centre, V{});
  for (int k = 1; k <= radius; ++k) sum = sum + V(w[k]) * (load(centre - k, V{}) + load(centre + k, V{}));
  return sum;
}

// Vectors smoothed together: each tap's sums are independent, so `block` of them hide the add latency that
// a single sum's chain of r dependent adds would wait on (the lanes' operations are unchanged).
constexpr int block = 4;

// tap_sum_row for `block` consecutive vectors starting at `centre`.
void tap_sum_row_block(const float* centre, float* out, const float* w, int radius) {
  Batch sum[block];
  for (int b = 0; b < block; ++b) sum[b] = Batch(w[0]) * load(centre + b * lanes, Batch{});
  for (int k = 1; k <= radius; ++k) {
    const Batch wk(w[k]);
    for (int b = 0; b < block; ++b) {
      const float* c = centre + b * lanes;
      sum[b] = sum[b] + wk * (load(c - k, Batch{}) + load(c + k, Batch{}));
    }
  }
  for (int b = 0; b < block; ++b) sum[b].store_unaligned(out + b * lanes);
}

void smooth_row(const float* padded, float* out, int width, const float* w, int radius) {
  const float* in = padded + radius;
  int x = 0;
  for (; x + block * lanes <= width; x += block * lanes) tap_sum_row_block(in + x, out + x, w, radius);
  for (; x + lanes <= width; x += lanes) tap_sum_row<Batch>(in + x, w, radius).store_unaligned(out + x);
  for (; x < width; ++x) out[x] = tap_sum_row<float>(in + x, w, radius);
}

// Rows per column pass and vectors per register block: the column_outputs·column_block sums, a row's
// vector and the weight stay in registers (32 of them with AVX-512, 16 otherwise). Measured on AVX-512:
// 8 rows a pass beat 4.
constexpr int column_outputs = lanes == 16 ? 8 : 4;
constexpr int column_block = 2;
static_assert(column_outputs <= max_column_outputs);

// tap_sum along columns for `outputs` consecutive rows, output o centred on rows[r + o], from the 2r +
// outputs rows. The outputs of one block of vectors are summed together, so each row's block is fetched
// from the ring (in L2) once and then read from L1 by the other outputs' taps: the column passes' loads
// from L2 were the filter's slowest step.
template <class V, int outputs, int count>
void tap_sum_columns(const float* const* rows, int x, float* const* out, const float* w, int radius) {
  V sum[outputs][count];
  for (int o = 0; o < outputs; ++o) {
    for (int i = 0; i < count; ++i) sum[o][i] = V(w[0]) * load(rows[radius + o] + x + i * lanes, V{});
  }
  for (int k = 1; k <= radius; ++k) {
    const V wk(w[k]);
    for (int o = 0; o < outputs; ++o) {
      const float* up = rows[radius + o - k] + x;
      const float* down = rows[radius + o + k] + x;
      for (int i = 0; i < count; ++i) {
        sum[o][i] = sum[o][i] + wk * (load(up + i * lanes, V{}) + load(down + i * lanes, V{}));
      }
    }
  }
  for (int o = 0; o < outputs; ++o) {
    for (int i = 0; i < count; ++i) store(out[o] + x + i * lanes, sum[o][i]);
  }
}

template <int outputs>
void smooth_columns_of(const float* const* rows, float* const* out, int width, const float* w, int radius) {
  int x = 0;
  for (; x + column_block * lanes <= width; x += column_block * lanes) {
    tap_sum_columns<Batch, outputs, column_block>(rows, x, out, w, radius);
  }
  for (; x + lanes <= width; x += lanes) tap_sum_columns<Batch, outputs, 1>(rows, x, out, w, radius);
  for (; x < width; ++x) tap_sum_columns<float, outputs, 1>(rows, x, out, w, radius);
}

void smooth_columns(const float* const* rows, float* const* out, int outputs, int width, const float* w, int radius) {
  switch (outputs) {
    case 1: return smooth_columns_of<1>(rows, out, width, w, radius);
    case 2: return smooth_columns_of<2>(rows, out, width, w, radius);
    case 3: return smooth_columns_of<3>(rows, out, width, w, radius);
    case 4: return smooth_columns_of<4>(rows, out, width, w, radius);
    case 5: return smooth_columns_of<std::min(5, column_outputs)>(rows, out, width, w, radius);
    case 6: return smooth_columns_of<std::min(6, column_outputs)>(rows, out, width, w, radius);
    case 7: return smooth_columns_of<std::min(7, column_outputs)>(rows, out, width, w, radius);
    default: return smooth_columns_of<column_outputs>(rows, out, width, w, radius);
  }
}

// (gx, gy) interleaved into 2·lanes floats at p.
#if defined(__AVX512F__)
void store_pairs(float* p, Batch gx, Batch gy) {
  const __m512i low = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const __m512i high = _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  _mm512_storeu_ps(p, _mm512_permutex2var_ps(gx, low, gy));
  _mm512_storeu_ps(p + 16, _mm512_permutex2var_ps(gx, high, gy));
}
#elif defined(__AVX__)
void store_pairs(float* p, Batch gx, Batch gy) {
  const __m256 t0 = _mm256_unpacklo_ps(gx, gy), t1 = _mm256_unpackhi_ps(gx, gy);  // per 128-bit lane
  _mm256_storeu_ps(p, _mm256_permute2f128_ps(t0, t1, 0x20));
  _mm256_storeu_ps(p + 8, _mm256_permute2f128_ps(t0, t1, 0x31));
}
#else
void store_pairs(float* p, Batch gx, Batch gy) {
  _mm_storeu_ps(p, _mm_unpacklo_ps(gx, gy));
  _mm_storeu_ps(p + 4, _mm_unpackhi_ps(gx, gy));
}
#endif
void store_pairs(float* p, float gx, float gy) {
  p[0] = gx;
  p[1] = gy;
}

// Steps 2–3 at pixels whose x − 1 and x + 1 are `west` and `east` (clamped by the caller at the borders).
template <class V>
void sobel_at(const float* above, const float* row, const float* below, int west, int x, int east,
              const RidgeSobelRow& out) {
  const V aw = load(above + west, V{}), ac = load(above + x, V{}), ae = load(above + east, V{});
  const V rw = load(row + west, V{}), re = load(row + east, V{});
  const V bw = load(below + west, V{}), bc = load(below + x, V{}), be = load(below + east, V{});
  const V sx = ((ae - aw) + V(2.0f) * (re - rw)) + (be - bw);
  const V sy = ((bw - aw) + V(2.0f) * (bc - ac)) + (be - ae);
  const V dx = sx * V(0.125f), dy = sy * V(0.125f);
  store_pairs(out.pairs + 2 * x, dx, dy);
  store(out.gxx + x, dx * dx);
  store(out.gxy + x, dx * dy);
  store(out.gyy + x, dy * dy);
}

void sobel_row(const float* above, const float* row, const float* below, int width, const RidgeSobelRow& out) {
  sobel_at<float>(above, row, below, 0, 0, std::min(1, width - 1), out);
  int x = 1;
  for (; x + lanes <= width - 1; x += lanes) sobel_at<Batch>(above, row, below, x - 1, x, x + 1, out);
  for (; x < width; ++x) sobel_at<float>(above, row, below, x - 1, x, std::min(x + 1, width - 1), out);
  // The last pixel's pair repeated once: the spec's clamped x1 = min(x0 + 1, W − 1).
  out.pairs[2 * width] = out.pairs[2 * width - 2];
  out.pairs[2 * width + 1] = out.pairs[2 * width - 1];
}

// Lanes 4j + k of the result's four vectors come from the four floats at base + offsets[4j + k], for the
// `lanes` offsets: a 4×4 transpose per 128-bit lane, so that each pixel costs one unaligned 16-byte load
// per row instead of four gathered elements (gathers profiled as the filter's largest cost).
#if defined(__AVX512F__)
__m512 chunks(const float* base, const std::int32_t* offsets, int k) {
  __m512 v = _mm512_castps128_ps512(_mm_loadu_ps(base + offsets[k]));
  v = _mm512_insertf32x4(v, _mm_loadu_ps(base + offsets[4 + k]), 1);
  v = _mm512_insertf32x4(v, _mm_loadu_ps(base + offsets[8 + k]), 2);
  return _mm512_insertf32x4(v, _mm_loadu_ps(base + offsets[12 + k]), 3);
}
__m512 unpack_low(__m512 a, __m512 b) { return _mm512_unpacklo_ps(a, b); }
__m512 unpack_high(__m512 a, __m512 b) { return _mm512_unpackhi_ps(a, b); }
__m512 low_halves(__m512 a, __m512 b) { return _mm512_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 1, 0)); }
__m512 high_halves(__m512 a, __m512 b) { return _mm512_shuffle_ps(a, b, _MM_SHUFFLE(3, 2, 3, 2)); }
#elif defined(__AVX__)
__m256 chunks(const float* base, const std::int32_t* offsets, int k) {
  const __m256 v = _mm256_castps128_ps256(_mm_loadu_ps(base + offsets[k]));
  return _mm256_insertf128_ps(v, _mm_loadu_ps(base + offsets[4 + k]), 1);
}
__m256 unpack_low(__m256 a, __m256 b) { return _mm256_unpacklo_ps(a, b); }
__m256 unpack_high(__m256 a, __m256 b) { return _mm256_unpackhi_ps(a, b); }
__m256 low_halves(__m256 a, __m256 b) { return _mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 1, 0)); }
__m256 high_halves(__m256 a, __m256 b) { return _mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 2, 3, 2)); }
#else
__m128 chunks(const float* base, const std::int32_t* offsets, int k) { return _mm_loadu_ps(base + offsets[k]); }
__m128 unpack_low(__m128 a, __m128 b) { return _mm_unpacklo_ps(a, b); }
__m128 unpack_high(__m128 a, __m128 b) { return _mm_unpackhi_ps(a, b); }
__m128 low_halves(__m128 a, __m128 b) { return _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 1, 0)); }
__m128 high_halves(__m128 a, __m128 b) { return _mm_shuffle_ps(a, b, _MM_SHUFFLE(3, 2, 3, 2)); }
#endif

// One image row of a sample's four corners: (gx, gy) at x0 and at x0 + 1.
struct RowCorners {
  Batch gx0, gy0, gx1, gy1;
};

RowCorners row_corners(const float* base, const std::int32_t* offsets) {
  const auto r0 = chunks(base, offsets, 0), r1 = chunks(base, offsets, 1);
  const auto r2 = chunks(base, offsets, 2), r3 = chunks(base, offsets, 3);
  const auto t0 = unpack_low(r0, r1), t1 = unpack_high(r0, r1), t2 = unpack_low(r2, r3), t3 = unpack_high(r2, r3);
  return {Batch(low_halves(t0, t2)), Batch(high_halves(t0, t2)), Batch(low_halves(t1, t3)), Batch(high_halves(t1, t3))};
}

struct Slopes {
  Batch gx, gy;
};

Batch interpolate(Batch v00, Batch v10, Batch v01, Batch v11, Batch tx, Batch ty) {
  const Batch a = v00 + tx * (v10 - v00);
  const Batch b = v01 + tx * (v11 - v01);
  return a + ty * (b - a);
}

// Step 5's bilinear samples of both gradients at positions already clamped into the image. Reading x0 + 1
// and y0 + 1 from the pairs' repeated last column and row gives the spec's clamped x1 and y1 to the bit.
Slopes bilinear(const RidgeResponseRow& r, Batch px, Batch py) {
  const Batch fx = xsimd::floor(px), fy = xsimd::floor(py);
  const IntBatch x0 = xsimd::batch_cast<std::int32_t>(fx), y0 = xsimd::batch_cast<std::int32_t>(fy);
  alignas(64) std::int32_t offsets[lanes];
  ((y0 - IntBatch(r.first_pair_row)) * IntBatch(r.pair_stride) + IntBatch(2) * x0).store_aligned(offsets);
  const RowCorners top = row_corners(r.pairs, offsets);
  const RowCorners bottom = row_corners(r.pairs + r.pair_stride, offsets);
  const Batch tx = px - fx, ty = py - fy;
  return {interpolate(top.gx0, top.gx1, bottom.gx0, bottom.gx1, tx, ty),
          interpolate(top.gy0, top.gy1, bottom.gy0, bottom.gy1, tx, ty)};
}

// 0, 1, …, lanes − 1.
Batch lane_indices() {
  alignas(64) static constexpr float indices[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  return Batch::load_aligned(indices);
}

// Step 4 for `lanes` pixels: the dominant eigenvector n of J.
void dominant_direction(const float* jxx, const float* jxy, const float* jyy, Batch& nx, Batch& ny) {
  const Batch d = Batch::load_unaligned(jxx) - Batch::load_unaligned(jyy);
  const Batch e = Batch(2.0f) * Batch::load_unaligned(jxy);
  const Batch q = xsimd::sqrt(d * d + e * e);
  const Batch c2 = xsimd::select(q > Batch(0.0f), d / q, Batch(1.0f));
  nx = xsimd::sqrt(pos((Batch(1.0f) + c2) * Batch(0.5f)));
  const Batch m = xsimd::sqrt(pos((Batch(1.0f) - c2) * Batch(0.5f)));
  // −m by a multiply: xsimd 8's AVX-512 negation is 0 − m, which turns −0 into +0 (the reference's −m flips
  // the sign bit).
  ny = xsimd::select(e < Batch(0.0f), Batch(-1.0f) * m, m);
}

// Step 5's flank slope s = g·n at u + side·σ·n (side −1: the left flank, +1: the right one) for the `lanes`
// pixels starting at x of row r.y.
Batch flank_slope(const RidgeResponseRow& r, int x, Batch nx, Batch ny, float side) {
  const Batch xs = Batch(static_cast<float>(x)) + lane_indices();  // x + l exactly (integers below 2^24)
  const Batch ys(static_cast<float>(r.y));
  const Batch ox = Batch(r.sigma) * nx, oy = Batch(r.sigma) * ny;
  const Batch max_x(static_cast<float>(r.width - 1)), max_y(static_cast<float>(r.height - 1));
  const Batch px = side < 0 ? xs - ox : xs + ox, py = side < 0 ? ys - oy : ys + oy;
  const Slopes g = bilinear(r, smaller(pos(px), max_x), smaller(pos(py), max_y));
  return g.gx * nx + g.gy * ny;
}

// The most vectors one chunk of a row holds in its scratch arrays.
constexpr int chunk_vectors = 8;

// Where one chunk reads J and updates the maps: each pointer addresses the chunk's first pixel.
struct ChunkPlanes {
  const float* jxx;
  const float* jxy;
  const float* jyy;
  float* response;
  float* normal_x;
  float* normal_y;
  float* sigma_out;
};

// Steps 4–6 for `count` ≤ chunk_vectors vectors of pixels starting at x, in three passes over the chunk
// (directions, left flanks, right flanks where needed): each pass is a short loop without a data-dependent
// branch, so the out-of-order core overlaps the square roots, the division and the sample loads of
// neighbouring vectors instead of waiting on one vector's long chain behind a mispredicted early exit.
void respond_chunk(const RidgeResponseRow& r, int x, int count, const ChunkPlanes& c) {
  alignas(64) float nx[chunk_vectors][lanes], ny[chunk_vectors][lanes], sl[chunk_vectors][lanes];
  for (int v = 0; v < count; ++v) {
    Batch bx, by;
    dominant_direction(c.jxx + v * lanes, c.jxy + v * lanes, c.jyy + v * lanes, bx, by);
    bx.store_aligned(nx[v]);
    by.store_aligned(ny[v]);
  }
  // σ·min(Pos(sl), ·) ≤ σ·Pos(sl) (a positive factor keeps the order through rounding): where that does not
  // beat the best scale so far in any lane, nothing changes and the right flank need not be sampled.
  int pending[chunk_vectors];
  int pending_count = 0;
  const Batch sigma(r.sigma);
  for (int v = 0; v < count; ++v) {
    const Batch s = flank_slope(r, x + v * lanes, Batch::load_aligned(nx[v]), Batch::load_aligned(ny[v]), -1.0f);
    s.store_aligned(sl[v]);
    pending[pending_count] = v;
    pending_count += xsimd::any(sigma * pos(s) > Batch::load_unaligned(c.response + v * lanes)) ? 1 : 0;
  }
  for (int i = 0; i < pending_count; ++i) {
    const int v = pending[i];
    const Batch bx = Batch::load_aligned(nx[v]), by = Batch::load_aligned(ny[v]);
    const Batch sr = flank_slope(r, x + v * lanes, bx, by, 1.0f);
    const Batch value = sigma * smaller(pos(Batch::load_aligned(sl[v])), pos(Batch(-1.0f) * sr));
    float* const response = c.response + v * lanes;
    const Batch best = Batch::load_unaligned(response);
    const auto better = value > best;
    xsimd::select(better, value, best).store_unaligned(response);
    float* const normal_x = c.normal_x + v * lanes;
    float* const normal_y = c.normal_y + v * lanes;
    float* const sigma_out = c.sigma_out + v * lanes;
    xsimd::select(better, bx, Batch::load_unaligned(normal_x)).store_unaligned(normal_x);
    xsimd::select(better, by, Batch::load_unaligned(normal_y)).store_unaligned(normal_y);
    xsimd::select(better, sigma, Batch::load_unaligned(sigma_out)).store_unaligned(sigma_out);
  }
}

void response_row(const RidgeResponseRow& r) {
  const int whole = r.width / lanes * lanes;
  for (int x = 0; x < whole; x += chunk_vectors * lanes) {
    const int count = std::min(chunk_vectors, (whole - x) / lanes);
    respond_chunk(r, x, count,
                  {r.jxx + x, r.jxy + x, r.jyy + x, r.response + x, r.normal_x + x, r.normal_y + x, r.sigma_out + x});
  }
  if (whole == r.width) return;
  // The tail: the same lanes on copies, lanes past the row repeating its last pixel, only real ones kept.
  alignas(64) float buffers[7][lanes];
  const int count = r.width - whole;
  const float* sources[7] = {r.jxx, r.jxy, r.jyy, r.response, r.normal_x, r.normal_y, r.sigma_out};
  for (int b = 0; b < 7; ++b) {
    for (int l = 0; l < lanes; ++l) buffers[b][l] = sources[b][whole + std::min(l, count - 1)];
  }
  respond_chunk(r, whole, 1, {buffers[0], buffers[1], buffers[2], buffers[3], buffers[4], buffers[5], buffers[6]});
  float* targets[4] = {r.response, r.normal_x, r.normal_y, r.sigma_out};
  for (int b = 0; b < 4; ++b) std::copy_n(buffers[3 + b], count, targets[b] + whole);
}

// Step M's halfway interpolation, as the reference writes it.
template <class V>
V halfway(V a, V b, V c, V d) {
  return V(0.5625f) * (b + c) - V(0.0625f) * (a + d);
}

void merge_columns(const float* const* rows, float* out, int width) {
  int x = 0;
  for (; x + lanes <= width; x += lanes) {
    halfway(Batch::load_unaligned(rows[0] + x), Batch::load_unaligned(rows[1] + x), Batch::load_unaligned(rows[2] + x),
            Batch::load_unaligned(rows[3] + x))
        .store_unaligned(out + x);
  }
  for (; x < width; ++x) out[x] = halfway(rows[0][x], rows[1][x], rows[2][x], rows[3][x]);
}

// The planes of step M's scratch: the coarse row widened to fine pixels.
enum WidePlane : int { wide_response, wide_near, wide_normal_x, wide_normal_y, wide_sigma };

// Widens the coarse pixels from i to fine pixels 2i (the column's value) and 2i + 1 (halfway to the next
// one); the direction, scale and covering response repeated on both.
template <class V>
void widen_at(const RidgeMergeRow& m, int i, float* const* wide) {
  const float* c = m.column + i;
  const V b = load(c, V{});
  store_pairs(wide[wide_response] + 2 * i, b, halfway(load(c - 1, V{}), b, load(c + 1, V{}), load(c + 2, V{})));
  const V near = load(m.response + i, V{}), nx = load(m.normal_x + i, V{}), ny = load(m.normal_y + i, V{});
  const V sigma = V(2.0f) * load(m.sigma + i, V{});
  store_pairs(wide[wide_near] + 2 * i, near, near);
  store_pairs(wide[wide_normal_x] + 2 * i, nx, nx);
  store_pairs(wide[wide_normal_y] + 2 * i, ny, ny);
  store_pairs(wide[wide_sigma] + 2 * i, sigma, sigma);
}

// Step 6 across levels at the fine pixels from x: the widened candidate where it is strictly better than
// the fine maps (all 0 when `fresh`: those are not read then).
template <class V>
void merge_at(const float* const* wide, float* const* fine, bool fresh, int x) {
  const auto old = [&](int p) { return fresh ? V(0.0f) : load(fine[p] + x, V{}); };
  const V candidate = choose(load(wide[wide_near] + x, V{}) > V(0.0f), load(wide[wide_response] + x, V{}), V(0.0f));
  const V best = old(0);
  const auto better = candidate > best;
  store(fine[0] + x, choose(better, candidate, best));
  for (int p = 1; p < 4; ++p) store(fine[p] + x, choose(better, load(wide[wide_normal_x + p - 1] + x, V{}), old(p)));
}

void merge_row(const RidgeMergeRow& m) {
  const int stride = merge_scratch_floats(m.coarse_width);
  float* const wide[5] = {m.scratch, m.scratch + stride, m.scratch + 2 * stride, m.scratch + 3 * stride,
                          m.scratch + 4 * stride};
  int i = 0;
  for (; i + lanes <= m.coarse_width; i += lanes) widen_at<Batch>(m, i, wide);
  for (; i < m.coarse_width; ++i) widen_at<float>(m, i, wide);
  int x = 0;
  for (; x + lanes <= m.width; x += lanes) merge_at<Batch>(wide, m.fine, m.fresh, x);
  for (; x < m.width; ++x) merge_at<float>(wide, m.fine, m.fresh, x);
}

}  // namespace

RidgeKernels ridge_kernels() {
  return {&holes_to_zero, &clear_holes,  &smooth_row,    column_outputs, &smooth_columns,
          &sobel_row,     &response_row, &merge_columns, &merge_row};
}

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
