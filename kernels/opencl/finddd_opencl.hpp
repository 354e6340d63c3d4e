// opencl backend of FINDDD: the vote planes and the descriptors (the integral images between them are the
// opencl integral hot path's).
#pragma once

#include <cstdint>
#include <string>

#include "weft/core/image.hpp"
#include "weft/core/orientation_bins.hpp"
#include "weft/core/support_grid.hpp"

namespace weft::opencl {

// Values as weft/reference/finddd.hpp defines them, bit for bit; sizes are checked by the dispatcher.
void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes);
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid);
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid);

// Whether this device can run FINDDD, its integral images included.
bool finddd_supported(std::string& why);

}  // namespace weft::opencl
