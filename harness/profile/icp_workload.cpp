// `weft profile icp`: ICP's correspondence step (seed 003 §IV-A) of the frame's surface against itself moved
// a little. The target is the organized cloud meshed on every 4th pixel, its 128³ distance field computed while
// preparing; the source is every valid point of the cloud under a pose 2° and 1 cm off, as an ICP iteration
// near convergence sees it. The loop is the correspondence kernel alone, the part that scales with the cloud.
#include <memory>
#include <numbers>
#include <vector>

#include "frame_cloud.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/harness/check/icp_cases.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/icp.hpp"

namespace weft::harness {
namespace {

constexpr int mesh_stride = 4;  // a 640×480 frame gives a 38k-triangle target, the benchmarks' order of size
constexpr int field_resolution = 128;
constexpr float field_padding_m = 0.05f;

// Two triangles per stride×stride quad whose four corners have a reading.
TriangleMesh frame_mesh(const OrganizedCloud& cloud) {
  const int columns = (cloud.width() - 1) / mesh_stride + 1, rows = (cloud.height() - 1) / mesh_stride + 1;
  std::vector<int> vertex(static_cast<std::size_t>(columns) * rows, -1);
  TriangleMesh mesh;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const int u = i * mesh_stride, v = j * mesh_stride;
      if (!cloud.valid(u, v)) continue;
      vertex[static_cast<std::size_t>(j) * columns + i] = static_cast<int>(mesh.vertices.size());
      mesh.vertices.emplace_back(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    }
  }
  for (int j = 0; j + 1 < rows; ++j) {
    for (int i = 0; i + 1 < columns; ++i) {
      const auto at = [&](int di, int dj) { return vertex[static_cast<std::size_t>(j + dj) * columns + i + di]; };
      const int a = at(0, 0), b = at(1, 0), c = at(0, 1), d = at(1, 1);
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(b, c, d);
    }
  }
  return mesh;
}

std::vector<Eigen::Vector3f> valid_points(const OrganizedCloud& cloud) {
  std::vector<Eigen::Vector3f> points;
  for (int v = 0; v < cloud.height(); ++v) {
    for (int u = 0; u < cloud.width(); ++u) {
      if (cloud.valid(u, v)) points.emplace_back(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
    }
  }
  return points;
}

}  // namespace

Workload icp_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx) {
  const OrganizedCloud cloud = profile_cloud(depth);
  const TriangleMesh target = frame_mesh(cloud);
  auto field = std::make_shared<DistanceField>(
      engine::fast_sweeping_field(target, grid_around(target, field_resolution, field_padding_m)));
  auto source = std::make_shared<std::vector<Eigen::Vector3f>>(valid_points(cloud));
  CaseRandom random(3);
  const RigidTransform pose = random_motion(random, 2 * std::numbers::pi / 180, 0.01);
  auto out = std::make_shared<icp::Correspondences>();
  Workload workload;
  workload.iteration = [field, source, pose, out, ctx] { icp::correspond(*field, *source, pose, *out, ctx); };
  workload.pixels = static_cast<double>(source->size());
  // Each vertex read once (3 floats); its grid point, closest point and distance written once (5 values).
  workload.bytes = workload.pixels * (3 * sizeof(float) + sizeof(std::int32_t) + 4 * sizeof(float));
  return workload;
}

}  // namespace weft::harness
