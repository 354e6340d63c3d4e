// Scalar reference of the multiscale ridge filter: the specification the fast backends are checked against.
#pragma once

#include <vector>

#include "weft/core/image.hpp"

namespace weft::reference {

// The function of kernels/include/weft/kernels/ridge.hpp, step by step; inputs are checked by the dispatcher.
void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas);

// The building blocks, for the peer tests against OpenCV: step 1 (G_σ * in, replicate border) and step 2
// (Sobel / 8, replicate border) of the spec.
Image<float> ridge_gaussian(ConstImageView<float> in, float sigma);
void ridge_sobel(ConstImageView<float> smoothed, Image<float>& gx, Image<float>& gy);

}  // namespace weft::reference
