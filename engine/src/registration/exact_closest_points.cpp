// Exact closest points through Embree 3's point queries: the BVH culls by the shrinking query radius, the
// callback below computes the closest point of each triangle it is offered.
#include "weft/engine/registration/exact_closest_points.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "weft/core/closest_point_triangle.hpp"
#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

struct Query {
  const TriangleMesh* mesh;
  Eigen::Vector3f point;
  Eigen::Vector3f best;
  float best_squared;
};

// Embree's per-primitive point-query callback: returns true when it shrank the query radius, which lets
// the traversal skip every BVH node farther than the best point so far.
bool closest_on_triangle(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<Query*>(args->userPtr);
  const Eigen::Vector3i& t = q->mesh->triangles[args->primID];
  const Eigen::Vector3f c =
      closest_point_on_triangle(q->point, q->mesh->vertices[t[0]], q->mesh->vertices[t[1]], q->mesh->vertices[t[2]]);
  const float d2 = (c - q->point).squaredNorm();
  if (!(d2 < q->best_squared)) return false;
  q->best_squared = d2;
  q->best = c;
  args->query->radius = std::sqrt(d2);
  return true;
}

int thread_count(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

struct ExactClosestPoints::Impl {
  TriangleMesh mesh;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

ExactClosestPoints::ExactClosestPoints(const TriangleMesh& target) : impl_(std::make_unique<Impl>()) {
  validate(target, "closest-point target");
  require(!target.triangles.empty(), ErrorCode::invalid_argument, "closest points on a mesh without triangles");
  impl_->mesh = target;
  impl_->device = rtcNewDevice("threads=1");  // the BVH build is small; weft's threads run the queries
  require(impl_->device != nullptr, ErrorCode::backend_unavailable, "Embree could not create a device");
  impl_->scene = rtcNewScene(impl_->device);
  RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree allocates its own (padded) buffers: it reads vertices with 16-byte loads past the last one.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), target.vertices.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), target.triangles.size()));
  for (std::size_t i = 0; i < target.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = target.vertices[i][k];
  }
  for (std::size_t i = 0; i < target.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(target.triangles[i][k]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl_->scene);
  require(rtcGetDeviceError(impl_->device) == RTC_ERROR_NONE, ErrorCode::invalid_argument,
          "Embree rejected the closest-point target mesh");
}

ExactClosestPoints::~ExactClosestPoints() = default;

Eigen::Vector3f ExactClosestPoints::closest(const Eigen::Vector3f& p) const {
  if (p.hasNaN()) return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  Query q{&impl_->mesh, p, Eigen::Vector3f::Zero(), std::numeric_limits<float>::infinity()};
  RTCPointQuery query{};
  query.x = p.x(), query.y = p.y(), query.z = p.z();
  query.time = 0;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl_->scene, &query, &context, closest_on_triangle, &q);
  return q.best;
}

std::vector<Eigen::Vector3f> ExactClosestPoints::closest(const std::vector<Eigen::Vector3f>& points,
                                                         int threads) const {
  std::vector<Eigen::Vector3f> out(points.size());
  const long long n = static_cast<long long>(points.size());
#pragma omp parallel for num_threads(thread_count(threads)) schedule(dynamic, 256)
  for (long long j = 0; j < n; ++j) out[j] = closest(points[j]);
  return out;
}

DistanceField exact_distance_field(const TriangleMesh& target, const GridSpec& grid, int threads) {
  DistanceField field(grid);
  validate(field, "exact distance-field grid");
  const ExactClosestPoints points(target);
  const long long n = static_cast<long long>(grid.point_count());
#pragma omp parallel for num_threads(thread_count(threads)) schedule(dynamic, 1024)
  for (long long i = 0; i < n; ++i) {
    const int x = static_cast<int>(i % grid.nx), y = static_cast<int>((i / grid.nx) % grid.ny),
              z = static_cast<int>(i / (static_cast<long long>(grid.nx) * grid.ny));
    const Eigen::Vector3f p = grid.position(x, y, z);
    const Eigen::Vector3f c = points.closest(p);
    field.closest_x[i] = c.x();
    field.closest_y[i] = c.y();
    field.closest_z[i] = c.z();
    field.distance_m[i] = (p - c).norm();
  }
  return field;
}

}  // namespace weft::engine
