// opencl backend of normal-based edge detection.
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"

namespace weft::opencl {

// Sizes and parameters are checked by the dispatcher; camera = {cx, cy, 1/fx, 1/fy} as floats.
void normal_edges(ConstImageView<float> frames, const float (&camera)[4], int spatial_radius, float threshold,
                  ImageView<std::uint8_t> edges);

// Whether this device can run the kernels (any OpenCL 1.2 device can).
bool normal_edges_supported(std::string& why);

}  // namespace weft::opencl
