// Triangle meshes: garments, the table, the reconstructed surfaces that ICP registers.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace weft {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;   // metres
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from the front
  std::vector<Eigen::Vector2f> uv;         // texture coordinates, one per vertex, or empty
};

// Checks every triangle's indices lie within the vertex list and every vertex is finite; throws weft::Error
// naming the first offending element and `what` (the mesh's origin, e.g. a file name).
void validate(const TriangleMesh& mesh, const char* what);

}  // namespace weft
