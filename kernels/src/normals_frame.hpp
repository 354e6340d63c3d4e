// Host-side helpers the simd and opencl normals share: how far a window can reach, and the centring of the
// covariance planes.
#pragma once

#include <bit>
#include <cstdint>

#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::normals {

// The largest window side any pixel may get from the smoothing size alone (step 3 of normals.hpp), 0 if none.
int largest_cap_side(const OrganizedCloud& cloud, const NormalParams& params);

// d = (p − reference)·scale for the covariance planes of rows [r0, r1): reference is their mean valid point
// and scale a power of two making every |d| ≤ 1, so float products can neither overflow nor lose a window's
// small spread to a large common offset (the cancellation in S2 − c·cᵀ/n); normals and curvature are
// invariant under both.
struct PlaneFrame {
  double reference[3] = {0.0, 0.0, 0.0};
  double scale = 1.0;
};
PlaneFrame plane_frame(const OrganizedCloud& cloud, int r0, int r1);

// The covariance planes: d_x, d_y, d_z, then the high parts of the six products of product_terms, then their
// low parts. A float product of two 24-bit d's would round to 24 bits, an error of ε·|d|² that band-wide
// offsets make large against a small window's spread; splitting each d into a 12-bit high part and the rest
// makes high·high exact and leaves the rounding to the low part, 2^−11 times smaller.
inline constexpr int covariance_planes = 15;
inline constexpr int product_terms[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

struct SplitProduct {
  float high;  // exact
  float low;   // a·b − high, rounded once per term
};
// Inline: it runs for six products of every pixel. high12(a) keeps a's 12 leading significant bits, so
// high12(a)·high12(b) fits a float's 24 exactly, and a − high12(a) is exact too.
inline float high12(float a) { return std::bit_cast<float>(std::bit_cast<std::uint32_t>(a) & 0xFFFFF000u); }
inline SplitProduct split_product(float a, float b) {
  const float ah = high12(a);
  const float bh = high12(b);
  const float al = a - ah;
  const float bl = b - bh;
  return {ah * bh, ah * bl + al * bh + al * bl};
}

}  // namespace weft::normals
