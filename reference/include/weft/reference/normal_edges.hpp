// Scalar reference of normal-based edge detection: the specification the fast backends are checked against.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"

namespace weft::reference {

inline constexpr std::uint8_t normal_edges_edge_value = 255;

// The function of kernels/include/weft/kernels/normal_edges.hpp with its float camera constants
// (cx, cy, 1/fx, 1/fy as floats); sizes and parameters are checked by the dispatcher.
void normal_edges(ConstImageView<float> frames, float cx, float cy, float inv_fx, float inv_fy, int spatial_radius,
                  float threshold, ImageView<std::uint8_t> edges);

}  // namespace weft::reference
