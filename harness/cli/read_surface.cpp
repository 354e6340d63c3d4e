// Registration inputs from disk: meshes through weft_io, PCD clouds as their valid points.
#include "read_surface.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "weft/core/error.hpp"
#include "weft/io/mesh_io.hpp"
#include "weft/io/pcd_io.hpp"

namespace weft::cli {

std::string lower_extension(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

TriangleMesh read_surface(const std::string& path) {
  if (lower_extension(path) != ".pcd") return io::read_mesh(path);
  const OrganizedCloud cloud = io::read_pcd(path);
  TriangleMesh points;
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      if (cloud.valid(u, v) && std::isfinite(cloud.x.at(u, v)) && std::isfinite(cloud.y.at(u, v)))
        points.vertices.emplace_back(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    }
  }
  require(!points.vertices.empty(), ErrorCode::bad_file, path + " has no valid points");
  return points;
}

}  // namespace weft::cli
