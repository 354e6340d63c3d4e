// Scaling before registration (seed 003 §IV-A, eqs. 6–7): the area-weighted centre and representative size
// of a mesh, and the factor l_T / l_S that brings the source to the target's size.
#pragma once

#include <Eigen/Core>

#include "weft/core/mesh.hpp"

namespace weft::engine {

struct MeshSize {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // c of eq. (6), metres
  double size_m = 0;                                 // l of eq. (7)
};

// Eq. (6) and (7) over the triangles (a_i their areas, g_i their barycentres). A mesh without triangles
// (a point cloud) weighs every vertex alike. Throws weft::Error for a mesh without vertices or whose
// triangles have no area at all.
MeshSize mesh_size(const TriangleMesh& mesh);

// l_T / l_S; throws weft::Error when the source's size is 0 (a single point).
double scale_factor(const MeshSize& source, const MeshSize& target);

// The source scaled by `factor` about its centre c (so c stays where it was).
TriangleMesh scaled_about_centre(const TriangleMesh& source, const MeshSize& size, double factor);

}  // namespace weft::engine
