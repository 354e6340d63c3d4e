// FINDDD row kernels, written once and compiled per SIMD target (cmake/WeftSimd.cmake) into their own
// namespace. Plain loops that the compiler vectorizes per target. Compiled with -ffp-contract=off: the vote
// is defined by separate IEEE multiplies and adds (orientation_bins.hpp), and a fused multiply-add would
// change its rounding.
#pragma once

#include "simd_kernels_prologue.hpp"

#include "finddd_simd.hpp"
#include "weft/core/compact_descriptor.hpp"

namespace weft::simd::WEFT_SIMD_NAMESPACE {
namespace {

// u of bin `bin` for the whole row into scratch_u: eq. (12), the operations of finddd::soft_vote in its
// order. A plain loop the compiler vectorizes for this target (the builtin √ vectorizes under
// -fno-math-errno, set for these translation units; √ of d² ≥ 0 or NaN never sets errno anyway).
void row_soft_votes(const VoteRow& r, int bin) {
  const float cx = r.centres[3 * bin], cy = r.centres[3 * bin + 1], cz = r.centres[3 * bin + 2];
  const float spacing = r.spacing;
  const float* __restrict nx = r.nx;
  const float* __restrict ny = r.ny;
  const float* __restrict nz = r.nz;
  float* __restrict out = r.scratch_u;
  for (int x = 0; x < r.width; ++x) {
    const float dx = cx - nx[x];
    const float dy = cy - ny[x];
    const float dz = cz - nz[x];
    const float dx2 = dx * dx;
    const float dy2 = dy * dy;
    const float dz2 = dz * dz;
    const float d2 = (dx2 + dy2) + dz2;
    const float u = 1.0f - __builtin_sqrtf(d2) / spacing;
    out[x] = u > 0.0f ? u : 0.0f;
  }
}

// (int)(u·255 + 0.5): u is already 0 where it was not > 0, and 0 quantizes to 0 (finddd::quantize_vote).
void quantize_row(const float* __restrict u, std::uint8_t* __restrict out, int width) {
  for (int x = 0; x < width; ++x) {
    const float scaled = u[x] * static_cast<float>(finddd::vote_scale);
    out[x] = static_cast<std::uint8_t>(static_cast<int>(scaled + 0.5f));
  }
}

// Hard votes: the largest u so far and its bin (as a float), updated only on a strictly larger u.
void track_nearest(const float* __restrict u, float* __restrict best_u, float* __restrict best_bin, int bin,
                   int width) {
  const float b = static_cast<float>(bin);
  for (int x = 0; x < width; ++x) {
    const bool larger = bin == 0 || u[x] > best_u[x];
    best_u[x] = larger ? u[x] : best_u[x];
    best_bin[x] = larger ? b : best_bin[x];
  }
}

void hard_vote_plane(const float* __restrict best_u, const float* __restrict best_bin, int bin,
                     std::uint8_t* __restrict out, int width) {
  const float b = static_cast<float>(bin);
  for (int x = 0; x < width; ++x) {
    out[x] = (best_bin[x] == b && best_u[x] > 0.0f) ? static_cast<std::uint8_t>(finddd::vote_scale) : 0;
  }
}

void votes(const VoteRow& r) {
  for (int b = 0; b < r.bins; ++b) {
    row_soft_votes(r, b);
    if (r.soft_voting)
      quantize_row(r.scratch_u, r.votes + b * r.vote_plane_stride, r.width);
    else
      track_nearest(r.scratch_u, r.scratch_best, r.scratch_best + r.width, b, r.width);
  }
  if (r.soft_voting) return;
  for (int b = 0; b < r.bins; ++b) {
    hard_vote_plane(r.scratch_best, r.scratch_best + r.width, b, r.votes + b * r.vote_plane_stride, r.width);
  }
}

// T = Σ_b box(support square) per pixel, added bin by bin (exact integers, any order gives the same sum).
void support_totals(const DescribeRow& r) {
  const int s = r.edges[r.cells_per_side];
  for (int i = 0; i < r.count; ++i) r.scratch_total[i] = 0;
  for (int b = 0; b < r.bins; ++b) {
    const std::int32_t* t = r.table + b * r.table_plane_stride + r.left;
    const std::int32_t* top = t + r.top * r.table_row_stride;
    const std::int32_t* bottom = t + (r.top + s) * r.table_row_stride;
    std::int32_t* __restrict total = r.scratch_total;
    for (int i = 0; i < r.count; ++i) total[i] += bottom[i + s] - bottom[i] - top[i + s] + top[i];
  }
}

// numerator/T where the pixel is valid (finite centre normal, T > 0), `invalid` elsewhere: 1/T and NaN for
// the float output (invalid pixels come out NaN), S/T and 0 for the compact one (they come out 0).
void inverse_totals(const DescribeRow& r, float numerator, float invalid) {
  for (int i = 0; i < r.count; ++i) {
    const bool finite = (r.nx[i] - r.nx[i] == 0.0f) && (r.ny[i] - r.ny[i] == 0.0f) && (r.nz[i] - r.nz[i] == 0.0f);
    const bool ok = finite && r.scratch_total[i] > 0;
    r.scratch_inverse[i] = ok ? numerator / static_cast<float>(r.scratch_total[i]) : invalid;
    r.valid[i] = ok ? 1 : 0;
  }
}

void cell_plane(const std::int32_t* __restrict r0, const std::int32_t* __restrict r1, int width,
                const float* __restrict inverse, float* __restrict out, int count) {
  for (int i = 0; i < count; ++i) {
    out[i] = static_cast<float>(r1[i + width] - r1[i] - r0[i + width] + r0[i]) * inverse[i];
  }
}

// The compact value (finddd::compact_value's operations, spelled out so they vectorize).
void compact_cell_plane(const std::int32_t* __restrict r0, const std::int32_t* __restrict r1, int width,
                        const float* __restrict inverse, std::uint8_t* __restrict out, int count) {
  for (int i = 0; i < count; ++i) {
    const float rounded = static_cast<float>(r1[i + width] - r1[i] - r0[i + width] + r0[i]) * inverse[i] + 0.5f;
    out[i] = static_cast<std::uint8_t>(static_cast<int>(rounded < 255.0f ? rounded : 255.0f));
  }
}

void describe(const DescribeRow& r) {
  support_totals(r);
  const bool compact = r.compact_descriptors != nullptr;
  inverse_totals(r, compact ? finddd::compact_scale(r.cells_per_side) : 1.0f, compact ? 0.0f : __builtin_nanf(""));
  const int g = r.cells_per_side;
  // Bin by bin: the g + 1 table rows of one bin stay in L1 while its g² cells are written (cell by cell
  // for all bins kept 41 bins' rows, 0.5 MB, in flight and measured slower).
  for (int b = 0; b < r.bins; ++b) {
    for (int cy = 0; cy < g; ++cy) {
      for (int cx = 0; cx < g; ++cx) {
        const int width = r.edges[cx + 1] - r.edges[cx];
        const std::int32_t* t = r.table + b * r.table_plane_stride + r.left + r.edges[cx];
        const std::ptrdiff_t plane = ((cy * g + cx) * r.bins + b) * r.descriptor_plane_stride;
        const std::int32_t* r0 = t + (r.top + r.edges[cy]) * r.table_row_stride;
        const std::int32_t* r1 = t + (r.top + r.edges[cy + 1]) * r.table_row_stride;
        if (compact)
          compact_cell_plane(r0, r1, width, r.scratch_inverse, r.compact_descriptors + plane, r.count);
        else
          cell_plane(r0, r1, width, r.scratch_inverse, r.descriptors + plane, r.count);
      }
    }
  }
}

}  // namespace

FindddRowKernels finddd_row_kernels() { return {&votes, &describe}; }

}  // namespace weft::simd::WEFT_SIMD_NAMESPACE
