// The closest point of a triangle to a point: shared by the fast-sweeping seeds and the Embree query.
#pragma once

#include <Eigen/Core>

namespace weft {

// Closest point to p on the (closed) triangle abc, by the Voronoi regions of its vertices, edges and face
// (Ericson, Real-Time Collision Detection, §5.1.5). Degenerate triangles (a point, a segment) are handled.
Eigen::Vector3f closest_point_on_triangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                          const Eigen::Vector3f& c);

}  // namespace weft
