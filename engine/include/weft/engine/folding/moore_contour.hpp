// The garment's contour in its segmentation mask (seed 002 §VI-A): Moore-neighbour border tracing (the
// paper's ref. [44]) of the outer boundary of the mask's largest 8-connected region.
#pragma once

#include <cstdint>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/perception/contour_types.hpp"

namespace weft::folding {

// The border pixels of the largest 8-connected region of non-zero pixels in `mask`, each once per visit,
// clockwise on the screen (image y down), starting at the region's first pixel in raster order. Holes are
// ignored; one-pixel-wide parts that the border passes twice appear twice. Empty for a mask with no non-zero pixel.
std::vector<contour::Pixel> moore_contour(ConstImageView<std::uint8_t> mask);

// The largest 8-connected region of non-zero pixels as a 0/255 mask (ties: the first in raster order).
Image<std::uint8_t> largest_region(ConstImageView<std::uint8_t> mask);

}  // namespace weft::folding
