// Triangle meshes in PLY and Wavefront OBJ files; every mesh read passes weft::validate.
//
// Faces: triangles are kept; a quad is split along the diagonal that keeps both halves facing the same
// way (right for non-convex quads too); a face with fewer than 3 or more than 4 corners is rejected.
// A mesh without vertices is rejected both ways: an empty mesh file is almost always a failed export.
#pragma once

#include <string>

#include "weft/core/mesh.hpp"

namespace weft::io {

// Dispatches on the extension (.ply or .obj, any case); anything else is an Error.
TriangleMesh read_mesh(const std::string& path);

// PLY, ascii or binary_little_endian: element vertex with x, y, z and optional texture coordinates (u v,
// s t, texture_u texture_v or texture_s texture_t), element face with a vertex_indices (or vertex_index)
// list. Other elements and properties are skipped. binary_big_endian, a short or over-long file, an index
// out of range and a non-finite vertex are rejected.
TriangleMesh read_ply(const std::string& path);

// OBJ: v, vt and f (v, v/vt, v//vn, v/vt/vn; negative indices count back). Normals, groups, materials and
// smoothing are ignored; free-form geometry and unknown statements are rejected, so a non-OBJ file fails.
// One uv per vertex: a vertex used with two different vt is duplicated, and when some corners have a vt and
// others do not the file is rejected.
TriangleMesh read_obj(const std::string& path);

// Binary little endian: float x y z [float u v], faces as uchar-counted int lists.
void write_ply(const std::string& path, const TriangleMesh& mesh);

// v (and vt) with 9 significant digits, so floats read back exactly; faces as 1-based v or v/vt corners.
void write_obj(const std::string& path, const TriangleMesh& mesh);

}  // namespace weft::io
