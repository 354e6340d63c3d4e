// Mesh validation: loaders and generators call it so a broken mesh fails where it was made.
#include "weft/core/mesh.hpp"

#include <string>

#include "weft/core/error.hpp"

namespace weft {

void validate(const TriangleMesh& mesh, const char* what) {
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    require(mesh.vertices[i].allFinite(), ErrorCode::invalid_argument,
            std::string(what) + ": vertex " + std::to_string(i) + " is not finite");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const bool in_range = (tri.array() >= 0).all() && (tri.array() < vertex_count).all();
    require(in_range, ErrorCode::invalid_argument,
            std::string(what) + ": triangle " + std::to_string(t) + " refers to a vertex outside 0.." +
                std::to_string(vertex_count - 1));
  }
  require(mesh.uv.empty() || mesh.uv.size() == mesh.vertices.size(), ErrorCode::size_mismatch,
          std::string(what) + ": " + std::to_string(mesh.uv.size()) + " texture coordinates for " +
              std::to_string(vertex_count) + " vertices");
}

}  // namespace weft
