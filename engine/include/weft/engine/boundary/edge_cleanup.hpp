// Normal-based edge bands are a few pixels wide and, where two nearby edges almost merge (a rim's inner and
// outer side), leave pinholes between them. Thinning turns every pinhole into a tiny ring, and each ring
// doubles the simple cycles through it (seed 004 §IV-B's exponential growth), so they are filled first.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"

namespace weft::contour {

// Sets to `fill_value` every 4-connected background component of `edges` with at most `max_area_px` pixels
// that does not touch the image border (a hole, not the outside). Returns the number of pixels filled.
int fill_small_holes(ImageView<std::uint8_t> edges, int max_area_px, std::uint8_t fill_value = 255);

}  // namespace weft::contour
