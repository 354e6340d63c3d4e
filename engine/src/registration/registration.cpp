// Scale, centre, rigid ICP on the fast-swept field, and the optional non-rigid step, timed per stage.
#include "weft/engine/registration/registration.hpp"

#include <chrono>

#include "weft/core/error.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/engine/registration/mesh_scaling.hpp"

namespace weft::engine {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Points become degenerate triangles: their closest point is the point itself.
TriangleMesh as_surface(const TriangleMesh& target) {
  if (!target.triangles.empty()) return target;
  TriangleMesh points = target;
  for (int i = 0; i < static_cast<int>(points.vertices.size()); ++i) points.triangles.emplace_back(i, i, i);
  return points;
}

}  // namespace

RegistrationResult register_meshes(const TriangleMesh& source, const TriangleMesh& target,
                                   const RegistrationOptions& options, const ExecutionContext& ctx) {
  require(!options.nonrigid || !source.triangles.empty(), ErrorCode::invalid_argument,
          "non-rigid registration needs a source mesh with triangles, not a point cloud");
  RegistrationResult r;
  const MeshSize source_size = mesh_size(source), target_size = mesh_size(target);
  r.scale = options.scale ? scale_factor(source_size, target_size) : 1.0;
  const TriangleMesh scaled = scaled_about_centre(source, source_size, r.scale);

  auto start = Clock::now();
  const TriangleMesh surface = as_surface(target);
  const DistanceField field =
      fast_sweeping_field(surface, grid_around(surface, options.grid_resolution, options.grid_padding_m));
  r.field_ms = ms_since(start);

  start = Clock::now();
  RigidTransform centring;
  centring.translation = (target_size.centre - source_size.centre).cast<float>();
  r.rigid = rigid_icp(field, scaled.vertices, centring, options.icp, ctx);
  r.rigid_ms = ms_since(start);
  r.total = r.rigid.transform;
  r.registered = scaled;
  for (Eigen::Vector3f& v : r.registered.vertices) v = r.total.rotation * v + r.total.translation;

  if (options.nonrigid) {
    start = Clock::now();
    NonrigidResult deformed = register_nonrigid(r.registered, field, options.nonrigid_options, ctx);
    r.nonrigid_ms = ms_since(start);
    r.nonrigid_before = deformed.before;
    r.nonrigid_after = deformed.after;
    r.registered = std::move(deformed.mesh);
    r.deformed = true;
  }
  return r;
}

}  // namespace weft::engine
