// Area-weighted centre and representative size of a mesh, seed 003 eqs. (6) and (7).
#include "weft/engine/registration/mesh_scaling.hpp"

#include <Eigen/Geometry>
#include <string>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

struct Weighted {
  Eigen::Vector3d point;
  double weight;
};

// (a_i, g_i) per triangle, or (1, v_i) per vertex for a mesh without triangles.
std::vector<Weighted> weighted_points(const TriangleMesh& mesh) {
  std::vector<Weighted> points;
  if (mesh.triangles.empty()) {
    for (const Eigen::Vector3f& v : mesh.vertices) points.push_back({v.cast<double>(), 1.0});
    return points;
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    points.push_back({(a + b + c) / 3.0, 0.5 * (b - a).cross(c - a).norm()});
  }
  return points;
}

}  // namespace

MeshSize mesh_size(const TriangleMesh& mesh) {
  require(!mesh.vertices.empty(), ErrorCode::invalid_argument, "the size of a mesh without vertices");
  validate(mesh, "mesh to scale");
  const std::vector<Weighted> points = weighted_points(mesh);
  double total = 0;
  MeshSize size;
  for (const Weighted& p : points) {
    size.centre += p.weight * p.point;
    total += p.weight;
  }
  require(total > 0, ErrorCode::invalid_argument, "the size of a mesh whose triangles all have zero area");
  size.centre /= total;  // eq. (6)
  for (const Weighted& p : points) size.size_m += p.weight * (p.point - size.centre).norm();
  size.size_m /= total;  // eq. (7)
  return size;
}

double scale_factor(const MeshSize& source, const MeshSize& target) {
  require(source.size_m > 0, ErrorCode::invalid_argument, "the source mesh has size 0: it cannot be scaled");
  return target.size_m / source.size_m;
}

TriangleMesh scaled_about_centre(const TriangleMesh& source, const MeshSize& size, double factor) {
  TriangleMesh scaled = source;
  for (Eigen::Vector3f& v : scaled.vertices) {
    v = (size.centre + factor * (v.cast<double>() - size.centre)).cast<float>();
  }
  return scaled;
}

}  // namespace weft::engine
