// Scalar reference of the multiscale ridge filter: the specification the fast backends are checked against.
#pragma once

#include <vector>

#include "weft/core/image.hpp"

namespace weft::reference {

// The function of kernels/include/weft/kernels/ridge.hpp, step by step; inputs are checked by the dispatcher.
void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels);

// The pyramid of the spec, shared by every backend so that they all pick the same levels and weights.
// The smallest σ, in a level's own pixels, that a scale may have to run at that level: 1, so that the
// default scales 2, 3, 4 and 6 px all run at level 1 (measured: level 2 for σ ≥ 4 moved ridge pixels on the
// rendered folds beyond 1 px of the crest).
inline constexpr float ridge_min_level_sigma = 1.0f;
// Step P's pre-blur, the binomial [1 4 6 4 1] / 16 as a half kernel (centre first).
inline const std::vector<float> ridge_pyramid_weights{0.375f, 0.25f, 0.0625f};
// Pixels along one side of level `level` of a side of `size` pixels: ceil(size / 2) per level.
int ridge_level_size(int size, int level);
// The level scale σ (in full-resolution pixels) runs at on a `width` × `height` input with levels up to
// `pyramid_levels` (spec step P).
int ridge_level(float sigma, int width, int height, int pyramid_levels);
// The Gaussian σ, in pixels of level `level`, that step 1 smooths with there (spec step P).
float ridge_smoothing_sigma(float sigma, int level);

// The building blocks, for the peer tests against OpenCV: step 1 (G_σ * in, replicate border), step 2
// (Sobel / 8, replicate border) and step P's reduction of the spec.
Image<float> ridge_gaussian(ConstImageView<float> in, float sigma);
void ridge_sobel(ConstImageView<float> smoothed, Image<float>& gx, Image<float>& gy);
Image<float> ridge_reduce(ConstImageView<float> in);

}  // namespace weft::reference
