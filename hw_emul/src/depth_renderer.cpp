// Embree ray casting and the structured-light sensor model.
#include "weft/hw_emul/depth_renderer.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

// A counter-based random stream (SplitMix64) so each pixel's noise depends on (seed, pixel) only, never on
// which thread rendered it.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double standard_normal(std::uint64_t seed, std::uint64_t pixel) {
  const double u1 = (static_cast<double>(mix(seed ^ mix(2 * pixel)) >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(mix(seed ^ mix(2 * pixel + 1)) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);  // Box–Muller
}

std::uint8_t to_srgb8(float linear) {
  const float clamped = std::min(1.0f, std::max(0.0f, linear));
  return static_cast<std::uint8_t>(std::lround(255.0f * std::pow(clamped, 1.0f / 2.2f)));
}

}  // namespace

struct DepthRenderer::Impl {
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;
  Scene scene;

  ~Impl() {
    if (rtc_scene) rtcReleaseScene(rtc_scene);
    if (device) rtcReleaseDevice(device);
  }

  struct Hit {
    bool found = false;
    float t = 0;
    unsigned object = 0, triangle = 0;
    float u = 0, v = 0;
    Eigen::Vector3f normal;
  };

  Hit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x(), rh.ray.org_y = origin.y(), rh.ray.org_z = origin.z();
    rh.ray.dir_x = direction.x(), rh.ray.dir_y = direction.y(), rh.ray.dir_z = direction.z();
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc_scene, &context, &rh);
    Hit hit;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.found = true;
    hit.t = rh.ray.tfar;
    hit.object = rh.hit.geomID;
    hit.triangle = rh.hit.primID;
    hit.u = rh.hit.u, hit.v = rh.hit.v;
    hit.normal = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
    return hit;
  }

  bool occluded(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    const Eigen::Vector3f d = to - from;
    RTCRay ray{};
    ray.org_x = from.x(), ray.org_y = from.y(), ray.org_z = from.z();
    ray.dir_x = d.x(), ray.dir_y = d.y(), ray.dir_z = d.z();
    ray.tnear = 1e-4f;  // leave the surface the ray starts on
    ray.tfar = 0.999f;
    ray.mask = 0xFFFFFFFFu;
    rtcOccluded1(rtc_scene, &context, &ray);
    return ray.tfar < 0;  // Embree marks an occluded ray with tfar = −inf
  }
};

DepthRenderer::DepthRenderer(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  validate(scene.camera);
  impl_->scene = scene;
  impl_->device = rtcNewDevice("threads=1");  // weft's own threads cast the rays; the BVH build is small
  require(impl_->device != nullptr, ErrorCode::backend_unavailable, "Embree could not create a device");
  impl_->rtc_scene = rtcNewScene(impl_->device);
  for (const SceneObject& object : impl_->scene.objects) {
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

DepthRenderer::~DepthRenderer() = default;

RenderedFrame DepthRenderer::render(std::uint64_t seed, const SensorModel& model) const {
  const Scene& scene = impl_->scene;
  const CameraIntrinsics& cam = scene.camera;
  const int w = cam.width, h = cam.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  RenderedFrame frame{Image<std::uint16_t>(w, h), Image<float>(w, h, 1, nan), Image<std::uint8_t>(w, h, 3),
                      Image<std::uint8_t>(w, h, 2), Image<float>(w, h, 2, nan)};
  const Eigen::Matrix3f rotation = scene.camera_to_world.linear();
  const Eigen::Vector3f eye = scene.camera_to_world.translation();
  const Eigen::Vector3f projector = scene.camera_to_world * Eigen::Vector3f(static_cast<float>(model.baseline_m), 0, 0);
  const double focal_baseline = cam.fx * model.baseline_m;  // disparity (px) = f·b / z
  const float cos_grazing = static_cast<float>(std::cos(model.grazing_limit_deg * 3.141592653589793 / 180.0));
  const Eigen::Vector3f light_direction = rotation.col(2);  // a lamp beside the camera

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // z-depth equals the ray parameter because the camera-frame direction has unit z.
      const Eigen::Vector3f direction = rotation * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx),
                                                                   static_cast<float>((v - cam.cy) / cam.fy), 1.0f);
      const Impl::Hit hit = impl_->cast(eye, direction);
      if (!hit.found) continue;
      const SceneObject& object = scene.objects[hit.object];
      const Eigen::Vector3i tri = object.mesh.triangles[hit.triangle];
      const float cos_view = std::abs(hit.normal.dot(direction.normalized()));
      frame.true_depth_m.at(u, v) = hit.t;
      frame.labels.at(u, v, 0) = static_cast<std::uint8_t>(object.garment_id);
      frame.labels.at(u, v, 1) = object.triangle_parts[hit.triangle];

      float stripe = 1.0f;
      if (!object.mesh.uv.empty()) {
        const Eigen::Vector2f uv = (1 - hit.u - hit.v) * object.mesh.uv[tri.x()] + hit.u * object.mesh.uv[tri.y()] +
                                   hit.v * object.mesh.uv[tri.z()];
        frame.uv.at(u, v, 0) = uv.x();
        frame.uv.at(u, v, 1) = uv.y();
        if (object.stripe_count > 0 && static_cast<int>(uv.y() * 2 * object.stripe_count) % 2 == 1) stripe = 0.6f;
      }
      const float shade = (0.3f + 0.7f * std::abs(hit.normal.dot(light_direction))) * stripe;
      for (int c = 0; c < 3; ++c) frame.rgb.at(u, v, c) = to_srgb8(object.colour[c] * shade);

      double z = hit.t;
      if (model.enabled) {
        const Eigen::Vector3f point = eye + hit.t * direction;
        if (cos_view < cos_grazing || impl_->occluded(point, projector)) continue;  // grazing, IR shadow
        const double sigma = model.axial_a + model.axial_b * (z - model.axial_c) * (z - model.axial_c);
        z += sigma * standard_normal(seed, static_cast<std::uint64_t>(v) * w + u);
        if (model.disparity_step_px > 0) {
          const double step = model.disparity_step_px;
          const double disparity = std::round(focal_baseline / z / step) * step;
          if (disparity <= 0) continue;
          z = focal_baseline / disparity;
        }
        if (z < model.min_range_m || z > model.max_range_m) continue;
      }
      frame.depth_mm.at(u, v) = static_cast<std::uint16_t>(std::min(65535.0, std::round(z * 1000.0)));
    }
  }
  return frame;
}

EmulatedRgbdCamera::EmulatedRgbdCamera(const Scene& scene, std::uint64_t seed, SensorModel model)
    : renderer_(scene), intrinsics_(scene.camera), next_seed_(seed), model_(model) {}

engine::RgbdFrame EmulatedRgbdCamera::capture() {
  RenderedFrame rendered = renderer_.render(next_seed_++, model_);
  engine::RgbdFrame frame;
  frame.depth.depth = std::move(rendered.depth_mm);
  frame.depth.depth_scale_m = 0.001;
  frame.depth.camera = intrinsics_;
  frame.rgb = std::move(rendered.rgb);
  return frame;
}

}  // namespace weft::hw_emul
