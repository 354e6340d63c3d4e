// Scalar reference of FINDDD (seed 000 §5): the vote planes and the descriptors read from their integral
// images. The integral images between the two are weft::reference::integral's (uint8 → int32).
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/core/orientation_bins.hpp"
#include "weft/core/support_grid.hpp"

namespace weft::reference {

// votes (normals' size, bins.count() planes): plane b = normal_votes(…)[b] of every pixel.
void finddd_votes(ConstImageView<float> normals, const finddd::OrientationBins& bins, bool soft_voting,
                  ImageView<std::uint8_t> votes);

// The descriptors of a window of `normals` (a region of the frame grown by the support square, so a square
// fits the region exactly when it fits the frame): output pixel (i, j) is region pixel
// (origin_x + i, origin_y + j); table is the (W+1)×(H+1)×o integral image of the region's votes. Values and
// layout as weft/kernels/finddd.hpp states. Sizes are checked by the dispatcher.
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<float> descriptors, ImageView<std::uint8_t> valid);
// The compact (uint8) values of the same pixels, as weft/kernels/finddd.hpp's "Compact output" states.
void finddd_describe(ConstImageView<std::int32_t> table, ConstImageView<float> normals, const finddd::SupportGrid& grid,
                     int origin_x, int origin_y, ImageView<std::uint8_t> descriptors, ImageView<std::uint8_t> valid);

}  // namespace weft::reference
