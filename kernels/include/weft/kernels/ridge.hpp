// Multiscale ridge (fold) filter: the curvilinear-structure filter of eq. (1) of the garment pick-up paper
// (seed 002, §III-A), computed the way the paper does for speed: Gaussian smoothing per scale, Sobel
// responses, the line direction from the structure (Harris) matrix, and per pixel the best of several scales.
// Optionally, scales of 2 px and more run on an octave pyramid (the classic scale-space shortcut): at level 1,
// half the resolution, each costs a quarter.
//
// The function, exactly (every backend performs these IEEE float operations in this order, without fused
// multiply-adds, so all four output planes are bit-identical across backends, SIMD targets and thread
// counts; see docs/hotpaths/ridge.md, "Tolerance"). `height` is a W×H height map (larger = closer to the camera, e.g.
// metres above the table); a NaN pixel means "no measurement".
//   0. h = height with every NaN replaced by 0 (the table plane); pixel coordinates outside an image are
//      clamped to the nearest edge (replicate border) in every step below.
//   P. The pyramid (weft::reference ridge_level*, ridge_reduce): level 0 is h; level l + 1 is level l
//      smoothed as in step 1 with the binomial half kernel {0.375, 0.25, 0.0625} ([1 4 6 4 1] / 16, what
//      cv::pyrDown blurs with) and kept at the even pixels, (⌈W/2⌉, ⌈H/2⌉) pixels; its pixel (i, j) sits
//      on (2i, 2j) below. A scale σ (full-resolution pixels) runs at the highest level l ≤
//      Params::pyramid_levels with σ ≥ 2^l (with 1 level, σ ≥ 2: all of the default scales) whose sides are
//      still ≥ min_side; there it
//      smooths with σ_l = sqrt(σ·σ − v_l) / 2^l, v_l = (4^l − 1) / 3 the variance the pre-blurs already
//      added (in float: sqrt of σ·σ − v_l, then the exact division), and takes eq. (1)'s flanks σ / 2^l of its
//      pixels away. Alias safety: the binomial passes 0.009 of a wave at 0.4 cycles/px (which decimation
//      folds to 0.1) and none at 0.5, and the pre-blurs and G_{σ_l} together have G_σ's variance, so what
//      reaches eq. (1) is as smooth as at full resolution.
//   For each level, coarsest first, and each of its scales in the order given (w = gaussian_half_kernel(σ_l),
//   r its radius, s = σ / 2^l, all in the level's pixels and on the level's heights):
//   1. S = G_{σ_l} * h, separably: t(x) = w0·h(x) + Σ_{k=1..r} wk·(h(x−k) + h(x+k)) along rows (k ascending,
//      each term one multiply then one add), then the same along the columns of t.
//   2. Sobel on S, scaled to a slope per pixel: gx = ((a + 2b) + c)·0.125 with a = S(x+1,y−1) − S(x−1,y−1),
//      b = S(x+1,y) − S(x−1,y), c = S(x+1,y+1) − S(x−1,y+1); gy likewise with a = S(x−1,y+1) − S(x−1,y−1),
//      b = S(x,y+1) − S(x,y−1), c = S(x+1,y+1) − S(x+1,y−1).
//   3. The structure (Harris) matrix J = G_{σ_l} * [gx·gx, gx·gy, gy·gy] (step 1's smoothing, same σ_l).
//   4. Its dominant eigenvector n, the direction across the line, in closed form without trigonometry:
//      d = Jxx − Jyy, e = 2·Jxy, q = sqrt(d·d + e·e), c2 = q > 0 ? d / q : 1 (cos 2θ),
//      nx = sqrt(max(0, (1 + c2)·0.5)), ny = ±sqrt(max(0, (1 − c2)·0.5)) with the sign of e (− when e < 0).
//   5. Eq. (1) with E_l, E_r the derivative across the line taken s to either side: g_l and g_r are (gx, gy)
//      bilinearly sampled at u ∓ s·n (position clamped to [0, W−1]×[0, H−1]; i0 = (int)floor(p),
//      i1 = min(i0 + 1, W−1), t = p − floor(p); v = a + ty·(b − a) with a = v00 + tx·(v10 − v00) and
//      b = v01 + tx·(v11 − v01)), s_l = g_l·n = gx_l·nx + gy_l·ny, s_r likewise, and
//      R_σ = s·min(Pos(s_l), Pos(−s_r)), Pos(x) = max(x, 0). R is a rising flank s before u and a falling
//      one s after it; the factor s makes the scales comparable (s·slope is a height, whatever the level).
//   6. Best scale at the level: the first σ (in the order given) with the largest R_σ > 0 wins; the level's
//      maps hold its R, n and s (0 where none is positive).
//   M. Then the maps of the level above, if any, are merged into the level's: at pixel (x, y), i = x / 2,
//      j = y / 2 (integer division), the coarse response interpolated down the columns,
//      c(i') = y even ? R(i', j) : half(R(i', j−1), R(i', j), R(i', j+1), R(i', j+2)), then along the row,
//      U = x even ? c(i) : half(c(i−1), c(i), c(i+1), c(i+2)), with half(a, b, c, d) = 0.5625·(b + c) −
//      0.0625·(a + d) (the Catmull–Rom cubic halfway: unlike a linear mean it puts a maximum between two
//      coarse pixels between them). The candidate is U where the covering coarse pixel's R(i, j) > 0, else
//      0; where it is strictly larger than the level's own response it replaces it, with n of that covering
//      pixel (never interpolated: n and −n are the same line) and the scale 2·s. So the finer level wins ties.
// Output `maps` (level 0's): W×H×4 planes — response (R of the best scale, 0 where none is positive or the
// input is NaN), normal_x and normal_y (n of the best scale; the fold runs along (−ny, nx); 0 where response
// is 0), sigma (the best σ, 0 where response is 0). n and −n describe the same line; the sign is the one above.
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
inline constexpr int max_pyramid_levels = 2;

struct Params {
  // Scales in pixels (Gaussian σ), each in [0.5, 32]; a fold of half-width ≈ σ responds best at σ.
  std::vector<float> sigmas{2.0f, 3.0f, 4.0f, 6.0f};
  // Pyramid levels above full resolution that scales may run at (step P), 0 to max_pyramid_levels. The
  // default 1 runs the default scales at half resolution, about 3.5 times faster than 0 (every scale at
  // full resolution, eq. (1) as the paper states it); the pile's refined ridge points stay within 1 px and
  // 10° of the crest as often (docs/hotpaths/ridge.md). 2 is faster still but loses the rendered folds' 1 px.
  int pyramid_levels = 1;
};

// Filters `height` (one plane, at least min_side × min_side) into `maps` (same size, plane_count planes).
// Throws weft::Error: invalid_argument for an empty, tiny or multi-plane input, an infinite or too large
// height, bad sigmas (none, more than max_scales, outside [0.5, 32]) or pyramid levels; size_mismatch for
// wrong maps.
void filter(ConstImageView<float> height, ImageView<float> maps, const Params& params = {},
            const ExecutionContext& ctx = {});

// Allocates the maps and filters into them.
Image<float> filter(ConstImageView<float> height, const Params& params = {}, const ExecutionContext& ctx = {});

}  // namespace weft::ridge
