// ICP correspondence kernels, written once and compiled per SIMD target (see cmake/WeftSimd.cmake), each
// into its own namespace (weft::simd::sse4_2, ::avx2, ::avx512). Built with -ffp-contract=off: the function
// is defined by separate IEEE multiplies and adds (kernels/include/weft/kernels/icp.hpp).
#pragma once

#include "simd_kernels_prologue.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "icp_simd.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

using Floats = xsimd::batch<float, WEFT_SIMD_ARCH>;
using Ints = xsimd::batch<std::int32_t, WEFT_SIMD_ARCH>;
constexpr int lanes = static_cast<int>(Floats::size);

// The lower cell corner along one axis: (p − origin)·inverse_spacing clamped to [0, n − 2], truncated.
Ints cell(Floats p, float origin, float inverse_spacing, int n) {
  const Floats u = xsimd::min(xsimd::max((p - Floats(origin)) * Floats(inverse_spacing), Floats(0.0f)),
                              Floats(static_cast<float>(n - 2)));
  return xsimd::to_int(u);  // truncation, exact for the non-negative u
}

// `lanes` vertices from j on: gathers of the interleaved source, eight corners each gathered from the
// three planes, the running minimum kept per lane with the corner that holds it.
void correspond_batch(const IcpFieldView& f, const float* source, const float* r, const float* t, int j,
                      std::int32_t* grid_point, float* closest, float* distance) {
  alignas(64) std::int32_t offsets[lanes];
  for (int l = 0; l < lanes; ++l) offsets[l] = 3 * (j + l);
  const Ints from = Ints::load_aligned(offsets);
  const Floats vx = Floats::gather(source, from), vy = Floats::gather(source + 1, from),
               vz = Floats::gather(source + 2, from);
  Floats p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = ((Floats(r[3 * k]) * vx + Floats(r[3 * k + 1]) * vy) + Floats(r[3 * k + 2]) * vz) + Floats(t[k]);
  const auto valid = (p[0] == p[0]) && (p[1] == p[1]) && (p[2] == p[2]);
  for (auto& q : p) q = xsimd::select(valid, q, Floats(0.0f));  // invalid lanes compute on 0 and are replaced

  const Ints cx = cell(p[0], f.origin[0], f.inverse_spacing, f.nx),
             cy = cell(p[1], f.origin[1], f.inverse_spacing, f.ny),
             cz = cell(p[2], f.origin[2], f.inverse_spacing, f.nz);
  const Ints base = (cz * Ints(f.ny) + cy) * Ints(f.nx) + cx;
  Floats best(0.0f), best_corner(0.0f), qx(0.0f), qy(0.0f), qz(0.0f);
  for (int corner = 0; corner < 8; ++corner) {
    const Ints i = base + Ints((corner & 1) + ((corner >> 1) & 1) * f.nx + (corner >> 2) * f.nx * f.ny);
    const Floats x = Floats::gather(f.closest_x, i), y = Floats::gather(f.closest_y, i),
                 z = Floats::gather(f.closest_z, i);
    const Floats ex = p[0] - x, ey = p[1] - y, ez = p[2] - z;
    const Floats d2 = (ex * ex + ey * ey) + ez * ez;
    if (corner == 0) {  // corner 0 is always taken, whatever its d² (the reference's first candidate)
      best = d2;
      qx = x, qy = y, qz = z;
      continue;
    }
    const auto better = d2 < best;
    best = xsimd::select(better, d2, best);
    best_corner = xsimd::select(better, Floats(static_cast<float>(corner)), best_corner);
    qx = xsimd::select(better, x, qx);
    qy = xsimd::select(better, y, qy);
    qz = xsimd::select(better, z, qz);
  }
  const Ints k = xsimd::to_int(best_corner);
  const Ints at[3] = {cx + (k & Ints(1)), cy + ((k >> 1) & Ints(1)), cz + (k >> 2)};
  const Ints chosen = (at[2] * Ints(f.ny) + at[1]) * Ints(f.nx) + at[0];

  // The tangent plane at q, its normal from the chosen grid point (icp.hpp).
  const Floats q[3] = {qx, qy, qz};
  Floats e[3];
  for (int a = 0; a < 3; ++a) e[a] = (Floats(f.origin[a]) + Floats(f.spacing) * xsimd::to_float(at[a])) - q[a];
  const Floats l2 = (e[0] * e[0] + e[1] * e[1]) + e[2] * e[2];
  const auto has_plane = l2 > Floats(f.min_normal_squared);
  const Floats length = xsimd::sqrt(l2);
  const Floats n[3] = {e[0] / length, e[1] / length, e[2] / length};
  const Floats s = ((p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1]) + (p[2] - q[2]) * n[2];
  qx = xsimd::select(has_plane, p[0] - s * n[0], qx);
  qy = xsimd::select(has_plane, p[1] - s * n[1], qy);
  qz = xsimd::select(has_plane, p[2] - s * n[2], qz);
  const Floats d = xsimd::select(has_plane, xsimd::abs(s), xsimd::sqrt(best));

  alignas(64) float out_x[lanes], out_y[lanes], out_z[lanes], out_d[lanes], out_valid[lanes];
  qx.store_aligned(out_x);
  qy.store_aligned(out_y);
  qz.store_aligned(out_z);
  d.store_aligned(out_d);
  xsimd::select(valid, Floats(1.0f), Floats(0.0f)).store_aligned(out_valid);
  chosen.store_unaligned(grid_point + j);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int l = 0; l < lanes; ++l) {
    float* c = closest + 3 * static_cast<std::ptrdiff_t>(j + l);
    const bool ok = out_valid[l] != 0.0f;
    c[0] = ok ? out_x[l] : nan;
    c[1] = ok ? out_y[l] : nan;
    c[2] = ok ? out_z[l] : nan;
    distance[j + l] = ok ? out_d[l] : nan;
    if (!ok) grid_point[j + l] = -1;
  }
}

// The last `count` < lanes vertices from j: correspond_batch on copies, the lanes past the end repeating
// the last vertex, only the real lanes' results kept (each lane depends on its own vertex alone).
void correspond_tail(const IcpFieldView& f, const float* source, const float* r, const float* t, int j, int count,
                     std::int32_t* grid_point, float* closest, float* distance) {
  alignas(64) float vertices[3 * lanes], lane_closest[3 * lanes], lane_distance[lanes];
  alignas(64) std::int32_t lane_grid_point[lanes];
  for (int l = 0; l < lanes; ++l) {
    std::copy_n(source + 3 * static_cast<std::ptrdiff_t>(j + std::min(l, count - 1)), 3, vertices + 3 * l);
  }
  correspond_batch(f, vertices, r, t, 0, lane_grid_point, lane_closest, lane_distance);
  std::copy_n(lane_grid_point, count, grid_point + j);
  std::copy_n(lane_closest, 3 * count, closest + 3 * static_cast<std::ptrdiff_t>(j));
  std::copy_n(lane_distance, count, distance + j);
}

void correspond(const IcpFieldView& field, const float* source, const float* r, const float* t, int first, int count,
                std::int32_t* grid_point, float* closest, float* distance) {
  const int end = first + count;
  int j = first;
  for (; j + lanes <= end; j += lanes) correspond_batch(field, source, r, t, j, grid_point, closest, distance);
  if (j < end) correspond_tail(field, source, r, t, j, end - j, grid_point, closest, distance);
}

}  // namespace

IcpKernels icp_kernels() { return {&correspond}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
