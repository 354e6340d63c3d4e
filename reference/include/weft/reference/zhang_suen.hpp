// Scalar reference of Zhang-Suen thinning: the specification the fast backends are checked against.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"

namespace weft::reference {

// The value of a skeleton pixel (weft::zhang_suen::skeleton_value; the dispatcher asserts they agree).
inline constexpr std::uint8_t zhang_suen_skeleton_value = 255;

// The function of kernels/include/weft/kernels/zhang_suen.hpp; sizes are checked by the dispatcher.
// Returns the number of iterations that deleted at least one pixel.
int zhang_suen(ConstImageView<std::uint8_t> binary, ImageView<std::uint8_t> skeleton);

}  // namespace weft::reference
