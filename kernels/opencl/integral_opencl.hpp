// opencl backend of integral images.
#pragma once

#include "weft/core/image.hpp"

namespace weft::opencl {

// Sizes and overflow are checked by the dispatcher. Throws weft::Error(backend_unavailable) when the device
// cannot do this sum type (double sums need cl_khr_fp64).
template <class In, class Sum>
void integral(ConstImageView<In> src, ImageView<Sum> table);

// Whether this device can compute every integral type pair (false without fp64).
bool integral_supported(std::string& why);

}  // namespace weft::opencl
