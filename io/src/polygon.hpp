// Turning a file's faces into weft triangles: the one place PLY and OBJ decide what a polygon becomes.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace weft::io {

// Appends the triangles of one face given by vertex indices: a triangle as is, a quad as two triangles split
// along the diagonal that keeps both facing the same way (right for a non-convex quad as well). Throws
// file_error(path, where + ...) for an index outside `vertices` or a face with fewer than 3 or more than 4
// corners.
void append_face(std::span<const int> corners, const std::vector<Eigen::Vector3f>& vertices,
                 std::vector<Eigen::Vector3i>& triangles, const std::string& path, const std::string& where);

}  // namespace weft::io
