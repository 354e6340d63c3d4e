// Embree scenes built from hw_emul Scenes, and single-ray queries into them.
#include "weft/hw_emul/ray_caster.hpp"

#include <embree3/rtcore.h>

#include "weft/core/error.hpp"

namespace weft::hw_emul {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;

  ~Impl() {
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
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree allocates its own (padded) buffers: it reads vertices with 16-byte loads past the last one.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), object.mesh.vertices.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), object.mesh.triangles.size()));
    for (std::size_t i = 0; i < object.mesh.vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = object.mesh.vertices[i][k];
    }
    for (std::size_t i = 0; i < object.mesh.triangles.size(); ++i) {
      for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(object.mesh.triangles[i][k]);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->rtc_scene, geometry);  // ids follow object order
    rtcReleaseGeometry(geometry);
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
