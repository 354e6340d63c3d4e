// opencl backend of Zhang-Suen thinning.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"

namespace weft::opencl {

// Sizes are checked by the dispatcher. Returns the number of iterations that deleted at least one pixel.
int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton);

// Whether this device can run the thinning kernels (any OpenCL 1.2 device with 64-bit integers can).
bool zhang_suen_supported(std::string& why);

}  // namespace weft::opencl
