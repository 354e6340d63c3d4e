// The reference PCA projection of FINDDD descriptors: the specification in weft/kernels/descriptor_pca.hpp,
// a scalar loop with double sums.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"

namespace weft::reference {

// projected plane k at a valid pixel = (float) Σ_j components[k·L + j] · (x_j − mean[j]), j ascending, in
// double; NaN at an invalid pixel. Sizes are checked by the caller.
void project_pca(ConstImageView<float> descriptors, ConstImageView<std::uint8_t> valid, const float* mean,
                 const float* components, int dimensions, ImageView<float> projected);

}  // namespace weft::reference
