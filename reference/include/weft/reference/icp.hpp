// Scalar reference of ICP's correspondence step on a distance field: the specification.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/rigid_transform.hpp"

namespace weft::reference {

// The function of kernels/include/weft/kernels/icp.hpp; the dispatcher validates the field and transform
// and sizes the outputs (one entry per source vertex).
void icp_correspond(const DistanceField& field, const std::vector<Eigen::Vector3f>& source,
                    const RigidTransform& transform, std::int32_t* grid_point, Eigen::Vector3f* closest,
                    float* distance_m);

}  // namespace weft::reference
