// Scalar reference of surface normals from organized clouds: the specification of weft/kernels/normals.hpp.
#pragma once

#include <cstdint>

#include "weft/core/image.hpp"
#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::reference {

// Steps 1–3 of weft/kernels/normals.hpp: each pixel's window side in pixels, 0 where there is no normal.
// The depth-change map and the exact chamfer distance (in integer tenths) are computed in two plain passes.
Image<std::int32_t> normal_window_sides(const OrganizedCloud& cloud, const normals::NormalParams& params);

// out is W×H×normals::normal_planes; the dispatcher has validated the cloud, the parameters and the sizes.
void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out);

}  // namespace weft::reference
