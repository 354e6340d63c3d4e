// Embree scenes built from hw_emul Scenes, and single-ray queries into them.
#include "weft/hw_emul/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <vector>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

// Quads per original edge of a smooth object's limit surface. A garment's 2 cm edges become 2.5 mm grid
// cells, about a pixel of the Kinect at 1 m. Rates 4 and 16 moved the pile-3 crest checks of
// tests/pipeline/ridge_rendered_test.cpp by no more than a few points either way.
constexpr float smooth_tessellation_rate = 8.0f;

// The two slots of a smooth object's vertex attributes: topology 1 gives each face its own three corners,
// interpolated linearly, so rtcInterpolate returns the hit's barycentric coordinates in its triangle.
constexpr unsigned corner_topology = 1;
constexpr unsigned corner_attribute_slot = 0;

void fill_vertices(RTCGeometry geometry, const TriangleMesh& mesh) {
  // Embree allocates its own (padded) buffers: it reads vertices with 16-byte loads past the last one.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.vertices[i][k];
  }
}

RTCGeometry flat_geometry(RTCDevice device, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  fill_vertices(geometry, mesh);
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  }
  return geometry;
}

// Catmull–Clark over the triangles as faces (Embree handles the garments' open boundaries and the seams
// where the two layers meet). The primitive id of a hit is its face, i.e. the original triangle; Embree's
// u, v for a non-quad face encode a sub-patch, so the triangle's barycentrics come from a second,
// face-varying topology whose corners are pinned (linear) and carry (0,0), (1,0), (0,1).
RTCGeometry smooth_geometry(RTCDevice device, const TriangleMesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SUBDIVISION);
  fill_vertices(geometry, mesh);
  const std::size_t faces = mesh.triangles.size();
  auto* sizes = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_FACE, 0, RTC_FORMAT_UINT, sizeof(unsigned), faces));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), 3 * faces));
  rtcSetGeometryTopologyCount(geometry, 2);
  auto* corners = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, corner_topology,
                                                                 RTC_FORMAT_UINT, sizeof(unsigned), 3 * faces));
  rtcSetGeometryVertexAttributeCount(geometry, 1);
  rtcSetGeometryVertexAttributeTopology(geometry, corner_attribute_slot, corner_topology);
  // Four floats per corner although two are used: Embree loads attributes 16 bytes at a time and checks
  // them, so the padding must hold zeros rather than the next corner's values or whatever lies beyond.
  auto* corner_uv =
      static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, corner_attribute_slot,
                                                  RTC_FORMAT_FLOAT4, 4 * sizeof(float), 3 * faces));
  const float barycentric[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  for (std::size_t f = 0; f < faces; ++f) {
    sizes[f] = 3;
    for (int k = 0; k < 3; ++k) {
      const std::size_t corner = 3 * f + static_cast<std::size_t>(k);
      indices[corner] = static_cast<unsigned>(mesh.triangles[f][k]);
      corners[corner] = static_cast<unsigned>(corner);
      corner_uv[4 * corner] = barycentric[k][0];
      corner_uv[4 * corner + 1] = barycentric[k][1];
      corner_uv[4 * corner + 2] = corner_uv[4 * corner + 3] = 0;
    }
  }
  rtcSetGeometrySubdivisionMode(geometry, corner_topology, RTC_SUBDIVISION_MODE_PIN_ALL);
  rtcSetGeometryTessellationRate(geometry, smooth_tessellation_rate);
  return geometry;
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;
  std::vector<RTCGeometry> smooth;  // per object: its subdivision geometry (kept for rtcInterpolate), or null

  ~Impl() {
    for (RTCGeometry g : smooth) {
      if (g) rtcReleaseGeometry(g);
    }
    if (rtc_scene) rtcReleaseScene(rtc_scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("threads=1");  // weft's own threads cast the rays; the BVH build is small
  require(impl_->device != nullptr, ErrorCode::backend_unavailable, "Embree could not create a device");
  impl_->rtc_scene = rtcNewScene(impl_->device);
  for (const SceneObject& object : scene.objects) {
    validate(object.mesh, "scene object");
    RTCGeometry geometry =
        object.smooth ? smooth_geometry(impl_->device, object.mesh) : flat_geometry(impl_->device, object.mesh);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->rtc_scene, geometry);  // ids follow object order
    if (object.smooth) {
      impl_->smooth.push_back(geometry);  // the scene holds a reference too; this one is released by ~Impl
    } else {
      impl_->smooth.push_back(nullptr);
      rtcReleaseGeometry(geometry);
    }
  }
  rtcCommitScene(impl_->rtc_scene);
  require(rtcGetDeviceError(impl_->device) == RTC_ERROR_NONE, ErrorCode::invalid_argument,
          "Embree rejected the scene geometry");
}

RayCaster::~RayCaster() = default;

RayHit RayCaster::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_t) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = origin.x(), rh.ray.org_y = origin.y(), rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x(), rh.ray.dir_y = direction.y(), rh.ray.dir_z = direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = max_t;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->rtc_scene, &context, &rh);
  RayHit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.found = true;
  hit.t = rh.ray.tfar;
  hit.object = rh.hit.geomID;
  hit.triangle = rh.hit.primID;
  hit.u = rh.hit.u, hit.v = rh.hit.v;
  if (RTCGeometry smooth = impl_->smooth[hit.object]) {
    float barycentric[2];
    rtcInterpolate0(smooth, rh.hit.primID, rh.hit.u, rh.hit.v, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, corner_attribute_slot,
                    barycentric, 2);
    hit.u = barycentric[0], hit.v = barycentric[1];
  }
  hit.normal = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  return hit;
}

bool RayCaster::occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const Eigen::Vector3f d = to - from;
  RTCRay ray{};
  ray.org_x = from.x(), ray.org_y = from.y(), ray.org_z = from.z();
  ray.dir_x = d.x(), ray.dir_y = d.y(), ray.dir_z = d.z();
  ray.tnear = 1e-4f;  // leave the surface the ray starts on
  ray.tfar = 0.999f;
  ray.mask = 0xFFFFFFFFu;
  rtcOccluded1(impl_->rtc_scene, &context, &ray);
  return ray.tfar < 0;  // Embree marks an occluded ray with tfar = −inf
}

}  // namespace weft::hw_emul
