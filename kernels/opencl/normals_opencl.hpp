// opencl backend of surface normals.
#pragma once

#include <string>

#include "weft/core/image.hpp"
#include "weft/core/normal_params.hpp"
#include "weft/core/point_cloud.hpp"

namespace weft::opencl {

// The dispatcher has validated the cloud, the parameters and the sizes. Throws weft::Error(backend_unavailable)
// without cl_khr_fp64 (sums and eigenvectors are computed in double).
void normals(const OrganizedCloud& cloud, const normals::NormalParams& params, ImageView<float> out);

// Whether this device can run it (false without fp64).
bool normals_supported(std::string& why);

}  // namespace weft::opencl
