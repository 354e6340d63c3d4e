// Normal-based edge kernels, written once and compiled per SIMD target (cmake/WeftSimd.cmake), each into its
// own namespace. Every lane performs the reference's float operations in the reference's order (the
// translation units are built with -ffp-contract=off); a skipped invalid term of the reference is an added
// +0 here, which leaves a sum unchanged since no sum of these steps is ever −0.
#pragma once

#include "simd_kernels_prologue.hpp"

#include <cmath>
#include <limits>

#include "normal_edges_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Batch = xsimd::batch<float, WEFT_SIMD_ARCH>;
using Mask = xsimd::batch_bool<float, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Batch::size);
static_assert(normal_edges_vector_floats % lanes == 0, "columns are a whole number of vectors");

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

Batch load(const float* p) { return Batch::load_unaligned(p); }
Mask is_valid(Batch v) { return v == v; }  // planes after step 1 hold a value or NaN

// Loads and selects of a scalar or of a vector of consecutive pixels, so a row's tail runs the vector code.
float load(const float* p, float) { return *p; }
Batch load(const float* p, Batch) { return load(p); }
float choose(bool c, float a, float b) { return c ? a : b; }
Batch choose(Mask c, Batch a, Batch b) { return xsimd::select(c, a, b); }

// Step 1 at the pixels from `frame` on: the mean of the frames' valid depths, NaN where there is none.
template <class V>
V temporal_at(const float* frame, std::ptrdiff_t plane_stride, int frames) {
  V sum(0.0f), n(0.0f);
  for (int i = 0; i < frames; ++i) {
    const V z = load(frame + i * plane_stride, V{});
    const auto valid = (z > V(0.0f)) && (z < V(inf));
    sum = sum + choose(valid, z, V(0.0f));
    n = n + choose(valid, V(1.0f), V(0.0f));
  }
  return choose(n > V(0.0f), sum / n, V(nan));
}

void temporal_row(const float* frame, std::ptrdiff_t plane_stride, int frames, int width, float* out) {
  int x = 0;
  for (; x + lanes <= width; x += lanes) temporal_at<Batch>(frame + x, plane_stride, frames).store_unaligned(out + x);
  for (; x < width; ++x) out[x] = temporal_at<float>(frame + x, plane_stride, frames);
}

void spatial_row(const float* t, std::ptrdiff_t stride, int radius, int columns, float* out) {
  for (int x = 0; x < columns; x += lanes) {
    Batch sum(0.0f), n(0.0f);
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        const Batch v = load(t + dy * stride + x + dx);
        const Mask valid = is_valid(v);
        sum += xsimd::select(valid, v, Batch(0.0f));
        n += xsimd::select(valid, Batch(1.0f), Batch(0.0f));
      }
    xsimd::select(is_valid(load(t + x)), sum / n, Batch(nan)).store_unaligned(out + x);
  }
}

struct Points {
  Batch x, y, z;
};

Points points(const float* s, Batch u, float v, const float* camera) {
  const Batch z = load(s);
  return {((u - Batch(camera[0])) * z) * Batch(camera[2]), ((Batch(v) - Batch(camera[1])) * z) * Batch(camera[3]), z};
}

Batch column_indices(int x) {
  alignas(64) float iota[lanes];
  for (int l = 0; l < lanes; ++l) iota[l] = static_cast<float>(x + l);
  return Batch::load_aligned(iota);
}

void normal_row(const float* s, std::ptrdiff_t stride, int v, int columns, const float* camera, float* nx, float* ny,
                float* nz) {
  const float vf = static_cast<float>(v), below = static_cast<float>(v + 1);
  for (int x = 0; x < columns; x += lanes) {
    const Batch u = column_indices(x), u_right = column_indices(x + 1);
    const Points p = points(s + x, u, vf, camera);
    const Points r = points(s + x + 1, u_right, vf, camera);
    const Points d = points(s + stride + x, u, below, camera);
    const Batch ax = r.x - p.x, ay = r.y - p.y, az = r.z - p.z;
    const Batch bx = d.x - p.x, by = d.y - p.y, bz = d.z - p.z;
    const Batch mx = ay * bz - az * by, my = az * bx - ax * bz, mz = ax * by - ay * bx;
    const Batch length2 = (mx * mx + my * my) + mz * mz;
    const Mask valid = (length2 > Batch(0.0f)) & (length2 < Batch(inf));
    const Batch length = xsimd::sqrt(length2);
    xsimd::select(valid, mx / length, Batch(nan)).store_unaligned(nx + x);
    xsimd::select(valid, my / length, Batch(nan)).store_unaligned(ny + x);
    xsimd::select(valid, mz / length, Batch(nan)).store_unaligned(nz + x);
  }
}

void edge_row(const float* nx, const float* ny, const float* nz, std::ptrdiff_t stride, int columns, float threshold,
              std::uint8_t* out) {
  for (int x = 0; x < columns; x += lanes) {
    const Batch cx = load(nx + x), cy = load(ny + x), cz = load(nz + x);
    Batch sum(0.0f), n(0.0f);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const std::ptrdiff_t at = dy * stride + x + dx;
        const Batch qx = load(nx + at);
        const Mask valid = is_valid(qx);
        const Batch dot = (cx * qx + cy * load(ny + at)) + cz * load(nz + at);
        sum += xsimd::select(valid, dot, Batch(0.0f));
        n += xsimd::select(valid, Batch(1.0f), Batch(0.0f));
      }
    const Mask edge = is_valid(cx) & (n > Batch(0.0f)) & (sum / n < Batch(threshold));
    alignas(64) float values[lanes];
    xsimd::select(edge, Batch(255.0f), Batch(0.0f)).store_aligned(values);
    for (int l = 0; l < lanes; ++l) out[x + l] = static_cast<std::uint8_t>(values[l]);
  }
}

}  // namespace

NormalEdgeKernels normal_edges_kernels() { return {&temporal_row, &spatial_row, &normal_row, &edge_row}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
