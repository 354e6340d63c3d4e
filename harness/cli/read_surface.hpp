// Reading a registration input for `weft register` and `weft regrasp`: a PLY/OBJ mesh or a PCD's points.
#pragma once

#include <string>

#include "weft/core/mesh.hpp"

namespace weft::cli {

// The file's extension, lower-cased, with its dot ("" when there is none).
std::string lower_extension(const std::string& path);

// A mesh, or a PCD's valid points as a mesh without triangles. Throws weft::Error for an unreadable file or
// a PCD without valid points.
TriangleMesh read_surface(const std::string& path);

}  // namespace weft::cli
