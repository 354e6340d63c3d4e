// Surface normals of an organized cloud from integral images (seed 000 §5; Holzer et al.'s method as PCL's
// IntegralImageNormalEstimation implements it), with PCL's depth-change-aware window.
//
// The function, per pixel p = (u, v) of a W×H cloud (every backend computes it; see "Tolerances" below):
//  1. Depth-change map. A pixel is an edge when it is missing (z not finite) or when, for one of its 4-neighbours
//     q, q is missing or |z_p − z_q| > 2·max_depth_change_factor·(|z_p| + 1) (PCL's test, evaluated from the
//     left/upper pixel of each pair, and it marks both pixels of the pair).
//  2. Distance map D(p): the chamfer distance to the nearest edge pixel, axis step 1, diagonal step 1.4 (PCL's
//     weights), computed exactly in integer tenths inside the image; W + H when the image has no edge at all.
//  3. Window. smoothing = min(D(p), normal_smoothing_size) (or min(D(p), normal_smoothing_size + z_p/10) with
//     depth_dependent_smoothing). The normal is NaN unless z_p is finite and smoothing > 2; otherwise the window
//     side is s = ⌊smoothing⌋ and the window is the s×s block starting at (u − ⌊s/2⌋, v − ⌊s/2⌋) (PCL's
//     placement: for even s it reaches one pixel further left/up than right/down). The normal is NaN when the
//     window does not lie inside the image (for average_3d_gradient: inside the image less its one-pixel rim,
//     where central differences are not defined). By construction every window pixel is then a valid point
//     with valid 4-neighbours (chamfer distance is 1-Lipschitz and the window's corners are at most 0.7·D away),
//     so there is no "too few points" case beyond these rules.
//  4a. covariance: C = Σ (q − q̄)(q − q̄)ᵀ over the window's s² points; the normal is the unit eigenvector of C's
//     smallest eigenvalue λ0, flipped so that n·p ≤ 0 (towards the viewpoint at the camera origin); curvature
//     = λ0 / (λ0 + λ1 + λ2). A window whose C has zero trace (all points equal) gets a NaN normal.
//  4b. average_3d_gradient: G_x = Σ (q(u+1, v) − q(u−1, v)), G_y = Σ (q(u, v+1) − q(u, v−1)) over the window;
//     n = normalize(G_y × G_x), flipped towards the origin; NaN when G_y × G_x = 0. Curvature is NaN (as in PCL).
//
// Output: a W×H image with 4 planes: 0 nx, 1 ny, 2 nz, 3 curvature; all four are NaN where there is no normal
// (curvature alone is NaN for average_3d_gradient). The validity of a pixel is isfinite(plane 0).
//
// Where weft differs from PCL 1.13 (tests/peer/normals_pcl_test.cpp measures it): PCL blanks a border band of
// ⌊normal_smoothing_size⌋ pixels on every side (BORDER_POLICY_IGNORE), weft blanks only where the window leaves
// the image; PCL's distance transform reads across row ends (PCL issues #3269/#3307) and skips the last row's
// and last column's depth-change tests, weft does neither — both only change pixels inside PCL's border band.
// PCL rounds the second-order sums to float before subtracting c·cᵀ/n; weft keeps them in double.
//
// Tolerances. The reference sums each window directly in double around the window's centre point and solves
// the 3×3 eigenproblem with Eigen; simd and opencl sum float products through weft::integral tables and solve
// in closed form. The validity mask is identical in every backend (the decision uses only z comparisons in
// float and integer distances); normals agree to the angle bound stated in harness/check/normals_check.cpp.
#pragma once

#include "weft/core/image.hpp"
#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::normals {

// NormalParams, Method and normal_planes: weft/core/normal_params.hpp.

// Validates and computes. Throws weft::Error: invalid_argument for an empty cloud, an infinite coordinate, a
// point that is finite in some coordinates and NaN in others, or bad parameters; size_mismatch when x, y and z
// or the output differ in size. A cloud with no valid point is not an error: its normal image is all NaN.
void compute(const OrganizedCloud& cloud, const NormalParams& params, ImageView<float> normals,
             const ExecutionContext& ctx = {});

// Allocates the W×H×4 output and computes it.
Image<float> compute(const OrganizedCloud& cloud, const NormalParams& params = {}, const ExecutionContext& ctx = {});

// Whether pixel (u, v) of a normal image has a normal.
inline bool has_normal(ConstImageView<float> normals, int u, int v) {
  return normals.at(u, v, 0) == normals.at(u, v, 0);
}

}  // namespace weft::normals
