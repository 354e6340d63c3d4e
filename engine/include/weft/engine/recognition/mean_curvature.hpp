// The mean-curvature channel of ARF's pixel tests (seed 002 §IV-B, Fig. 3b): the mean curvature of the
// depth surface, from a depth image alone.
#pragma once

#include "weft/core/image.hpp"

namespace weft::engine {

// Two-plane ARF view from a depth image in metres (NaN: no reading): plane 0 the depth, plane 1 the mean
// curvature H (1/m) of the surface z(x, y), x and y in metres at the pixel's range (pitch z / focal_px):
//   H = ((1 + zx²) zyy − 2 zx zy zxy + (1 + zy²) zxx) / (2 (1 + zx² + zy²)^{3/2}),
// from central differences over the 3×3 neighbourhood; 0 where any of it is NaN or on the border.
Image<float> arf_view_channels(ConstImageView<float> depth_m, float focal_px);

}  // namespace weft::engine
