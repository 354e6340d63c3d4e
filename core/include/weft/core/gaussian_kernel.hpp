// The sampled Gaussian every weft smoothing uses, computed once on the host so that every backend
// multiplies by the very same float weights.
#pragma once

#include <vector>

namespace weft {

// Half of the normalized, sampled Gaussian of standard deviation `sigma_px`, truncated at radius
// ceil(3σ): element k is exp(−k²/2σ²) / Σ_{j=−r..r} exp(−j²/2σ²), computed in double and rounded to float
// (the same weights as cv::getGaussianKernel(2r + 1, σ, CV_32F)). Element 0 is the centre tap; size r + 1.
// Throws weft::Error(invalid_argument) unless 0 < σ ≤ 64.
std::vector<float> gaussian_half_kernel(double sigma_px);

// ceil(3σ): the radius gaussian_half_kernel truncates at.
int gaussian_radius(double sigma_px);

}  // namespace weft
