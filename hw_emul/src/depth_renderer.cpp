// Embree ray casting and the structured-light sensor model.
#include "weft/hw_emul/depth_renderer.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/hw_emul/ray_caster.hpp"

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
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);  // Box–Muller
}

std::uint8_t to_srgb8(float linear) {
  const float clamped = std::min(1.0f, std::max(0.0f, linear));
  return static_cast<std::uint8_t>(std::lround(255.0f * std::pow(clamped, 1.0f / 2.2f)));
}

}  // namespace

struct DepthRenderer::Impl {
  Scene scene;
  RayCaster caster;
  explicit Impl(const Scene& s) : scene(s), caster(s) {}
};

DepthRenderer::DepthRenderer(const Scene& scene) {
  validate(scene.camera);
  impl_ = std::make_unique<Impl>(scene);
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
  const float cos_grazing = static_cast<float>(std::cos(model.grazing_limit_deg * std::numbers::pi / 180.0));
  const Eigen::Vector3f light_direction = rotation.col(2);  // a lamp beside the camera

#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // z-depth equals the ray parameter because the camera-frame direction has unit z.
      const Eigen::Vector3f direction = rotation * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx),
                                                                   static_cast<float>((v - cam.cy) / cam.fy), 1.0f);
      const RayHit hit = impl_->caster.cast(eye, direction);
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
        if (cos_view < cos_grazing || impl_->caster.occluded(point, projector)) continue;  // grazing, IR shadow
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

engine::RgbdFrame to_rgbd_frame(RenderedFrame&& rendered, const CameraIntrinsics& camera) {
  engine::RgbdFrame frame;
  frame.depth.depth = std::move(rendered.depth_mm);
  frame.depth.depth_scale_m = 0.001;
  frame.depth.camera = camera;
  frame.rgb = std::move(rendered.rgb);
  return frame;
}

engine::RgbdFrame EmulatedRgbdCamera::capture() {
  return to_rgbd_frame(renderer_.render(next_seed_++, model_), intrinsics_);
}

}  // namespace weft::hw_emul
