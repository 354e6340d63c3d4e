// Multiscale ridge (fold) filter: the curvilinear-structure filter of eq. (1) of the garment pick-up paper
// (seed 002, §III-A), computed the way the paper does for speed: Gaussian smoothing per scale, Sobel
// responses, the line direction from the structure (Harris) matrix, and per pixel the best of several scales.
//
// The function, exactly (every backend performs these IEEE float operations in this order, without fused
// multiply-adds, so all four output planes are bit-identical across backends, SIMD targets and thread
// counts; see README "Tolerances"). `height` is a W×H height map (larger = closer to the camera, e.g. metres
// above the table); a NaN pixel means "no measurement".
//   0. h = height with every NaN replaced by 0 (the table plane); pixel coordinates outside the image are
//      clamped to the nearest edge (replicate border) in every step below.
//   For each scale σ of `sigmas` (w = gaussian_half_kernel(σ), r its radius):
//   1. S = G_σ * h, separably: t(x) = w0·h(x) + Σ_{k=1..r} wk·(h(x−k) + h(x+k)) along rows (k ascending,
//      each term one multiply then one add), then the same along the columns of t.
//   2. Sobel on S, scaled to a slope per pixel: gx = ((a + 2b) + c)·0.125 with a = S(x+1,y−1) − S(x−1,y−1),
//      b = S(x+1,y) − S(x−1,y), c = S(x+1,y+1) − S(x−1,y+1); gy likewise with a = S(x−1,y+1) − S(x−1,y−1),
//      b = S(x,y+1) − S(x,y−1), c = S(x+1,y+1) − S(x+1,y−1).
//   3. The structure (Harris) matrix J = G_σ * [gx·gx, gx·gy, gy·gy] (step 1's smoothing, same σ).
//   4. Its dominant eigenvector n, the direction across the line, in closed form without trigonometry:
//      d = Jxx − Jyy, e = 2·Jxy, q = sqrt(d·d + e·e), c2 = q > 0 ? d / q : 1 (cos 2θ),
//      nx = sqrt(max(0, (1 + c2)·0.5)), ny = ±sqrt(max(0, (1 − c2)·0.5)) with the sign of e (− when e < 0).
//   5. Eq. (1) with E_l, E_r the derivative across the line taken σ to either side: g_l and g_r are (gx, gy)
//      bilinearly sampled at u ∓ σ·n (position clamped to [0, W−1]×[0, H−1]; i0 = (int)floor(p),
//      i1 = min(i0 + 1, W−1), t = p − floor(p); v = a + ty·(b − a) with a = v00 + tx·(v10 − v00) and
//      b = v01 + tx·(v11 − v01)), s_l = g_l·n = gx_l·nx + gy_l·ny, s_r likewise, and
//      R_σ = σ·min(Pos(s_l), Pos(−s_r)), Pos(x) = max(x, 0). R is a rising flank σ before u and a falling
//      one σ after it; the factor σ makes the scales comparable (σ·slope is a height).
//   6. Best scale: the first σ (in the order given) with the largest R_σ > 0 wins.
// Output `maps`: W×H×4 planes — response (R of the best scale, 0 where none is positive or the input is
// NaN), normal_x and normal_y (n of the best scale; the fold runs along (−ny, nx); 0 where response is 0),
// sigma (the best σ, 0 where response is 0). n and −n describe the same line; the sign is the one above.
#pragma once

#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::ridge {

// The planes of the output maps.
enum Plane : int { response_plane = 0, normal_x_plane = 1, normal_y_plane = 2, sigma_plane = 3 };
inline constexpr int plane_count = 4;

// Smallest width and height: the filter needs at least a Sobel window's worth of real pixels per axis.
inline constexpr int min_side = 5;
// Largest |height| accepted: step 4 squares squared slopes, which must stay below float overflow.
inline constexpr float max_abs_height = 1e8f;
inline constexpr int max_scales = 8;

struct Params {
  // Scales in pixels (Gaussian σ), each in [0.5, 32]; a fold of half-width ≈ σ responds best at σ.
  std::vector<float> sigmas{2.0f, 3.0f, 4.0f, 6.0f};
};

// Filters `height` (one plane, at least min_side × min_side) into `maps` (same size, plane_count planes).
// Throws weft::Error: invalid_argument for an empty, tiny or multi-plane input, an infinite or too large
// height, or bad sigmas (none, more than max_scales, outside [0.5, 32]); size_mismatch for wrong maps.
void filter(ConstImageView<float> height, ImageView<float> maps, const Params& params = {},
            const ExecutionContext& ctx = {});

// Allocates the maps and filters into them.
Image<float> filter(ConstImageView<float> height, const Params& params = {}, const ExecutionContext& ctx = {});

}  // namespace weft::ridge
