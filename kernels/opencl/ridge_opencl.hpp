// opencl backend of the multiscale ridge filter.
#pragma once

#include <string>
#include <vector>

#include "weft/core/image.hpp"

namespace weft::opencl {

// Sizes and values are checked by the dispatcher.
void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas, int pyramid_levels);

// Whether this device can run the ridge kernels (any OpenCL 1.2 device can).
bool ridge_supported(std::string& why);

}  // namespace weft::opencl
