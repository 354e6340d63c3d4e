// Face triangulation shared by the mesh readers.
#include "polygon.hpp"

#include <Eigen/Geometry>

#include "file_bytes.hpp"

namespace weft::io {

void append_face(std::span<const int> corners, const std::vector<Eigen::Vector3f>& vertices,
                 std::vector<Eigen::Vector3i>& triangles, const std::string& path, const std::string& where) {
  const int vertex_count = static_cast<int>(vertices.size());
  for (const int index : corners) {
    if (index < 0 || index >= vertex_count) {
      throw file_error(path, where + ": vertex index " + std::to_string(index) + " is out of range (the file has " +
                                 std::to_string(vertex_count) + " vertices)");
    }
  }
  if (corners.size() == 3) {
    triangles.emplace_back(corners[0], corners[1], corners[2]);
    return;
  }
  if (corners.size() != 4) {
    throw file_error(path, where + ": a face with " + std::to_string(corners.size()) +
                               " corners; weft reads triangles and quads only");
  }
  // Diagonal 0-2 is inside the quad exactly when triangles 012 and 023 turn the same way; otherwise 1-3 is.
  const Eigen::Vector3f& a = vertices[corners[0]];
  const Eigen::Vector3f& b = vertices[corners[1]];
  const Eigen::Vector3f& c = vertices[corners[2]];
  const Eigen::Vector3f& d = vertices[corners[3]];
  const bool split_02 = (b - a).cross(c - a).dot((c - a).cross(d - a)) >= 0.0f;
  if (split_02) {
    triangles.emplace_back(corners[0], corners[1], corners[2]);
    triangles.emplace_back(corners[0], corners[2], corners[3]);
  } else {
    triangles.emplace_back(corners[0], corners[1], corners[3]);
    triangles.emplace_back(corners[1], corners[2], corners[3]);
  }
}

}  // namespace weft::io
