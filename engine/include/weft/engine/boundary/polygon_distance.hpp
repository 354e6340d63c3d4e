// How far a point lies from a closed 3D polygon (a boundary component's polygon, a garment's rim): the least
// distance to any of its edges, the last closing back to the first.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace weft::boundary {

// Infinity for an empty polygon; a single point's distance for one corner.
double distance_to_polygon(const std::vector<Eigen::Vector3d>& polygon, const Eigen::Vector3d& p);

}  // namespace weft::boundary
