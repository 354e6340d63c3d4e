// ARF data from hw_emul's hanging garments (see arf_hw_emul_dataset.hpp).
#include "weft/harness/arf/arf_hw_emul_dataset.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/mean_curvature.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/garment.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::harness {
namespace {
constexpr float visible_within_m = 0.02f;  // a grasp point is seen when the surface at its pixel is this close
constexpr float plane_radius_m = 0.06f;    // the surface plane around the grasp point: vertices this close
constexpr float inside_radius_m = 0.15f;   // which side is the garment's inside: vertices this close

const Eigen::Vector3f world_down{0, 0, -1};

// One settled configuration to render: a garment instance held by one of its lowest points.
struct Configuration {
  int garment_class = 0;
  hw_emul::Garment hanging;  // world frame, settled
  int grasp_vertex = 0;
  float turn_rad = 0;  // how it came to hang turned on the gripper
  std::uint64_t sensor_seed = 0;
};

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = a ^ (b + 0x9E3779B97F4A7C15ULL + (a << 6) + (a >> 2));
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Instance i of class c: its own seed, proportions (make_garment's ±8 %), size and material, and which of
// the symmetric lowest points holds it.
Configuration settle(const HwEmulArfOptions& o, int c, int i) {
  const HwEmulArfClass& k = hw_emul_arf_classes()[c];
  CaseRandom random(mix(mix(o.seed, static_cast<std::uint64_t>(c)), static_cast<std::uint64_t>(i)));
  hw_emul::GarmentOptions shape;
  shape.vertex_spacing_m = o.vertex_spacing_m;
  shape.size_scale = static_cast<float>(random.uniform(0.9, 1.1));
  const hw_emul::Garment flat =
      hw_emul::make_garment(hw_emul::parse_garment_type(k.garment_type), random.bits(), shape);
  // Limp to stiff fabric. (The areal density would change nothing: XPBD's hanging shape does not depend
  // on a uniform mass scale.)
  hw_emul::ClothParameters cloth;
  cloth.bend_compliance = static_cast<float>(std::exp(random.uniform(std::log(1e-4), std::log(8e-4))));
  const std::size_t held = static_cast<std::size_t>(i) % k.held_landmarks.size();
  Configuration out;
  out.garment_class = c;
  out.hanging = hw_emul::hang(flat, {k.held_landmarks[held]}, {o.gripper}, cloth, o.crumple_m, random.bits());
  out.grasp_vertex = flat.landmarks.at(k.grasp_landmarks[held]);
  out.turn_rad = static_cast<float>(random.uniform(0, 2 * std::numbers::pi_v<float>));
  out.sensor_seed = random.bits();
  return out;
}

// The turn of view v: the gripper turns the garment about the vertical through it.
Eigen::Isometry3f view_turn(const HwEmulArfOptions& o, const Configuration& g, int v) {
  const float angle =
      g.turn_rad + 2 * std::numbers::pi_v<float> * static_cast<float>(v) / static_cast<float>(o.viewpoints);
  return Eigen::Translation3f(o.gripper) * Eigen::AngleAxisf(angle, world_down) * Eigen::Translation3f(-o.gripper);
}

// The pose p (seed 002 §IV): parallel to the ground, in the surface plane around the grasp point, pointing
// into the garment as a gripper approaching the point from outside would. The plane's normal is the least
// principal axis of the nearby vertices (a sewn edge's vertex has both layers' triangles around it, whose
// normals cancel, so triangle normals are no use there).
Eigen::Vector3f pose_vector(const TriangleMesh& mesh, int vertex) {
  const Eigen::Vector3f g = mesh.vertices[vertex];
  Eigen::Vector3f near_mean = Eigen::Vector3f::Zero(), inside = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> near;
  for (const Eigen::Vector3f& x : mesh.vertices) {
    const float d = (x - g).norm();
    if (d < plane_radius_m) near.push_back(x), near_mean += x;
    if (d < inside_radius_m) inside += x - g;
  }
  near_mean /= static_cast<float>(near.size());
  Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
  for (const Eigen::Vector3f& x : near) covariance += (x - near_mean) * (x - near_mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eigen(covariance);
  Eigen::Vector3f p = world_down.cross(eigen.eigenvectors().col(0));
  Eigen::Vector3f inward = inside;
  inward.z() = 0;
  if (p.norm() < 0.1f) p = inward;  // a horizontal patch: any horizontal direction lies in it
  if (p.dot(inward) < 0) p = -p;
  p.z() = 0;
  return p.norm() > 0 ? Eigen::Vector3f(p.normalized()) : Eigen::Vector3f::UnitX();
}

// Whether the rendered surface near the point's pixel is the point itself.
bool visible(const hw_emul::RenderedFrame& frame, const CameraIntrinsics& camera, const Eigen::Vector3f& point) {
  if (!(point.z() > 0)) return false;
  const int u = static_cast<int>(std::lround(camera.fx * point.x() / point.z() + camera.cx));
  const int v = static_cast<int>(std::lround(camera.fy * point.y() / point.z() + camera.cy));
  for (int y = std::max(0, v - 1); y <= std::min(camera.height - 1, v + 1); ++y) {
    for (int x = std::max(0, u - 1); x <= std::min(camera.width - 1, u + 1); ++x) {
      if (std::abs(frame.true_depth_m.at(x, y) - point.z()) < visible_within_m) return true;
    }
  }
  return false;
}

engine::ArfGarmentViews render_views(const HwEmulArfOptions& o, const Configuration& g) {
  const Eigen::Isometry3f camera_to_world = hw_emul::look_at(o.camera_eye, o.camera_target, -world_down);
  const Eigen::Isometry3f world_to_camera = camera_to_world.inverse();
  const Eigen::Vector3f pose = pose_vector(g.hanging.mesh, g.grasp_vertex);
  hw_emul::SensorModel sensor;
  sensor.enabled = o.sensor_noise;
  engine::ArfGarmentViews out;
  out.garment_class = g.garment_class;
  for (int v = 0; v < o.viewpoints; ++v) {
    const Eigen::Isometry3f turn = view_turn(o, g, v);
    hw_emul::Scene scene;
    scene.camera = o.camera;
    scene.camera_to_world = camera_to_world;
    hw_emul::add_garment(scene, g.hanging, turn);
    const hw_emul::RenderedFrame frame = hw_emul::DepthRenderer(scene).render(mix(g.sensor_seed, v), sensor);
    Image<float> depth(o.camera.width, o.camera.height, 1, std::numeric_limits<float>::quiet_NaN());
    int x0 = o.camera.width, y0 = o.camera.height, x1 = -1, y1 = -1;
    for (int y = 0; y < o.camera.height; ++y) {
      for (int x = 0; x < o.camera.width; ++x) {
        const std::uint16_t mm = frame.depth_mm.at(x, y);
        if (mm == 0) continue;
        depth.at(x, y) = 0.001f * mm;
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
    }
    require(x1 >= 0, ErrorCode::invalid_argument, "hw_emul ARF data: a hanging garment is out of the camera's view");
    out.views.push_back(engine::arf_view_channels(depth.view(), static_cast<float>(o.camera.fx)));
    out.boxes.push_back({x0, y0, x1 - x0 + 1, y1 - y0 + 1});
    const Eigen::Vector3f grasp = world_to_camera * (turn * g.hanging.mesh.vertices[g.grasp_vertex]);
    out.grasp.push_back(grasp);
    out.pose.push_back(world_to_camera.linear() * (turn.linear() * pose));
    out.grasp_visible.push_back(visible(frame, o.camera, grasp) ? 1 : 0);
  }
  return out;
}

// Runs job(i) for i in [0, count) on `threads` threads; each writes only its own result, so the output
// does not depend on the thread count. The first exception is rethrown.
template <class Job>
void for_each_parallel(int count, int threads, const Job& job) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    for (int i = next++; i < count && !failed; i = next++) {
      try {
        job(i);
      } catch (...) {
        if (!failed.exchange(true)) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

// Fig. 3c's lowest points, one class each (two for T-shirts and shorts, one for the others, the symmetric
// ones alternating between instances), and the desired grasp points that let the garment unfold under
// gravity: the towel's corner along the long edge; for tops a shoulder (the far one when held by a sleeve,
// the near one when held by the hem); for bottoms a waist corner. The paper draws these in its figure
// without naming them; these are weft's reading of it.
const std::vector<HwEmulArfClass>& hw_emul_arf_classes() {
  static const std::vector<HwEmulArfClass> classes{
      {"towel/corner",
       "towel",
       {"corner_a", "corner_b", "corner_c", "corner_d"},
       {"corner_d", "corner_c", "corner_b", "corner_a"}},
      {"tshirt/sleeve", "tshirt", {"right_sleeve_end", "left_sleeve_end"}, {"left_shoulder", "right_shoulder"}},
      {"tshirt/hem", "tshirt", {"right_bottom_corner", "left_bottom_corner"}, {"right_shoulder", "left_shoulder"}},
      {"shirt/sleeve", "shirt", {"right_sleeve_end", "left_sleeve_end"}, {"left_shoulder", "right_shoulder"}},
      {"shorts/leg", "shorts", {"right_leg_outer", "left_leg_outer"}, {"right_waist", "left_waist"}},
      {"shorts/waist", "shorts", {"right_waist", "left_waist"}, {"left_waist", "right_waist"}},
      {"trousers/leg", "trousers", {"right_leg_outer", "left_leg_outer"}, {"right_waist", "left_waist"}},
  };
  return classes;
}

ArfDataset hw_emul_hanging_garments(const HwEmulArfOptions& o) {
  require(o.instances_per_class >= 1 && o.viewpoints >= 1 && o.viewpoints <= 256 && o.threads >= 0,
          ErrorCode::invalid_argument, "hw_emul ARF data: options out of range");
  validate(o.camera);
  const Eigen::Vector3f forward = (o.camera_target - o.camera_eye).normalized();
  require(std::abs(forward.z()) < 1e-4f, ErrorCode::invalid_argument,
          "hw_emul ARF data: the camera must look level, so the gripper axis is its y axis");
  const int classes = static_cast<int>(hw_emul_arf_classes().size());
  const int count = classes * o.instances_per_class;
  std::vector<engine::ArfGarmentViews> garments(static_cast<std::size_t>(count));
  const int threads = o.threads > 0 ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for_each_parallel(count, std::min(threads, count), [&](int j) {
    // Instance-major order, as synthetic_hanging_garments: a prefix of instances is a smaller data set.
    const Configuration g = settle(o, j % classes, j / classes);
    garments[static_cast<std::size_t>(j)] = render_views(o, g);
  });

  ArfDataset data;
  data.classes = classes;
  data.viewpoints = o.viewpoints;
  data.garments = std::move(garments);
  const Eigen::Isometry3f world_to_camera = hw_emul::look_at(o.camera_eye, o.camera_target, -world_down).inverse();
  data.gripper = world_to_camera * o.gripper;
  for (int j = 0; j < count; ++j) {
    for (int v = 0; v < o.viewpoints; ++v) data.samples.push_back({j, v});
  }
  return data;
}

}  // namespace weft::harness
