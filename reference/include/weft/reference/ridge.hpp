// Scalar reference of the multiscale ridge filter: the specification the fast backends are checked against.
#pragma once

#include <vector>

#include "weft/core/image.hpp"

namespace weft::reference {

// The function of kernels/include/weft/kernels/ridge.hpp, step by step; inputs are checked by the dispatcher.
void ridge(ConstImageView<float> height, ImageView<float> maps, const std::vector<float>& sigmas);

}  // namespace weft::reference
