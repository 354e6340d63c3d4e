// opencl backend of ICP's correspondence step.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/rigid_transform.hpp"

namespace weft::opencl {

// Validated by the dispatcher; outputs hold one entry per source vertex.
void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m);

// Whether this device can run the correspondence kernel (any OpenCL 1.2 device can).
bool icp_supported(std::string& why);

}  // namespace weft::opencl
