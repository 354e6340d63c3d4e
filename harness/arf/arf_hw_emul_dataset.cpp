// ARF data from hw_emul's hanging garments (see arf_hw_emul_dataset.hpp).
#include "weft/harness/arf/arf_hw_emul_dataset.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <optional>
#include <thread>

#include "weft/core/error.hpp"
#include "weft/engine/recognition/hanging_view.hpp"
#include "weft/engine/tasks/robot_loop.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/garment.hpp"
#include "weft/hw_emul/scene.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::harness {
namespace {
constexpr float visible_within_m = 0.02f;  // a grasp point is seen when the surface at its pixel is this close
constexpr float plane_radius_m = 0.06f;    // the surface plane around the grasp point: vertices this close
constexpr float inside_radius_m = 0.15f;   // which side is the garment's inside: vertices this close
constexpr int lowest_point_draws = 3;      // random first grasps tried before hanging from the landmark itself
// A lowest vertex this far (on the flat garment) from every lowest point of Fig. 3c hangs the garment from
// none of the forest's classes, so its draw is rejected rather than labelled with the nearest one.
constexpr float lowest_point_radius_m = 0.08f;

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

// The lowest point of Fig. 3c of `type` nearest to `vertex` on the flat garment: its class, which of its
// symmetric landmarks, and how far.
struct NearestLowestPoint {
  int garment_class = -1;
  std::size_t held = 0;
  float distance_m = INFINITY;
};

NearestLowestPoint nearest_lowest_point(const hw_emul::Garment& flat, const std::string& type, int vertex) {
  NearestLowestPoint best;
  const auto& classes = hw_emul_arf_classes();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    if (classes[c].garment_type != type) continue;
    for (std::size_t h = 0; h < classes[c].held_landmarks.size(); ++h) {
      const float d =
          (flat.mesh.vertices[flat.landmarks.at(classes[c].held_landmarks[h])] - flat.mesh.vertices[vertex]).norm();
      if (d < best.distance_m) best = {static_cast<int>(c), h, d};
    }
  }
  return best;
}

// One training garment's draws, in this order: size, shape and colour, the workcell's seed, the fabric's
// stiffness, the drop; and the garment dropped crumpled on the pile area, ready for a workcell.
struct Instance {
  hw_emul::Garment flat;
  hw_emul::WorkcellOptions cell;
  std::vector<hw_emul::Garment> dropped;
};

Instance draw_instance(const HwEmulArfOptions& o, const std::string& type, CaseRandom& random) {
  hw_emul::GarmentOptions shape;
  shape.vertex_spacing_m = o.vertex_spacing_m;
  shape.size_scale = static_cast<float>(random.uniform(0.9, 1.1));
  Instance g;
  g.flat = hw_emul::make_garment(hw_emul::parse_garment_type(type), random.bits(), shape);
  g.cell.seed = random.bits();
  // Limp to stiff fabric: flexural rigidity from 0.4 to 3.2 times the default light cotton's.
  g.cell.cloth.bending_rigidity_nm = static_cast<float>(std::exp(random.uniform(std::log(4e-6), std::log(3.2e-5))));
  g.dropped = hw_emul::on_pile_area(hw_emul::drop_and_crumple({g.flat}, random.bits(), g.cell.cloth));
  return g;
}

// Where a vertex of the workcell's only garment is now.
Eigen::Vector3d vertex_position(hw_emul::Workcell& cell, int vertex) {
  return cell.world().simulation().positions()[static_cast<std::size_t>(vertex)].cast<double>();
}

// The lowest vertex of a garment held up in the workcell.
int lowest_vertex(hw_emul::Workcell& cell) {
  const auto& v = cell.world().simulation().positions();  // the workcell's only garment
  return static_cast<int>(
      std::min_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); }) - v.begin());
}

// Arm 1 regrasps the hanging garment at its lowest point, the fingertips just below it so the tip is
// between the jaws (as the loop does), or higher on the cloth; throws weft::Error when it cannot.
void regrasp(hw_emul::Workcell& cell, const Eigen::Vector3d& point) {
  for (double above_m : {-engine::lowest_point_reach_m, 0.0, 0.02}) {
    if (cell.regrasp(1, engine::pointing_down(point + Eigen::Vector3d(0, 0, above_m), std::numbers::pi / 2))) return;
  }
  throw Error(ErrorCode::invalid_argument, "the regrasp closed on nothing");
}

// Instance i of class c: its own seed, proportions (make_garment's ±8 %), size and material. It comes to
// hang from its lowest point the way the robot loop brings it there (seed 002 Fig. 1a–b), in a workcell of
// its own with the loop's jaw grippers: dropped crumpled on the table, picked at a random point, held up at
// the viewing point, regrasped by the other arm at its lowest vertex and handed over. A pick whose lowest
// vertex is nearer another class's lowest point, or far from every one, is given up and another drawn,
// from the garment as it was dropped (not as the failed pick left it, draped over an arm); after
// lowest_point_draws the garment is lifted by class c's landmark itself, and when no regrasp closes on
// cloth even then, it is hung from that landmark in the air (hw_emul::hang).
Configuration settle_at_lowest_point(const HwEmulArfOptions& o, int c, int i) {
  const HwEmulArfClass& k = hw_emul_arf_classes()[c];
  CaseRandom random(mix(mix(o.seed, static_cast<std::uint64_t>(c)), static_cast<std::uint64_t>(i)));
  const Instance g = draw_instance(o, k.garment_type, random);
  const hw_emul::Garment& flat = g.flat;
  const hw_emul::WorkcellOptions& w = g.cell;
  std::optional<hw_emul::Workcell> cell;
  const Eigen::Vector3d view_point = o.gripper.cast<double>();
  const auto position = [&](int vertex) { return vertex_position(*cell, vertex); };
  std::size_t held = static_cast<std::size_t>(i) % k.held_landmarks.size();
  for (int draw = 0; draw <= lowest_point_draws && !(cell && cell->gripper(1).holding()); ++draw) {
    const bool last = draw == lowest_point_draws;  // no draw came: lift it by the landmark itself
    const int picked =
        last ? flat.landmarks.at(k.held_landmarks[held]) : static_cast<int>(random.bits() % flat.mesh.vertices.size());
    const double yaw = random.uniform(0, std::numbers::pi);
    cell.emplace(g.dropped, w);
    try {
      if (!cell->grasp_from_pile(0, position(picked), yaw, 0.5)) throw Error(ErrorCode::invalid_argument, "missed");
      cell->hold_up(0, view_point);
      const int lowest = last ? picked : lowest_vertex(*cell);
      const NearestLowestPoint nearest = nearest_lowest_point(flat, k.garment_type, lowest);
      if (!last && nearest.distance_m > lowest_point_radius_m) throw Error(ErrorCode::invalid_argument, "no class");
      if (!last && nearest.garment_class != c) throw Error(ErrorCode::invalid_argument, "another class");
      if (!last) held = nearest.held;
      regrasp(*cell, position(lowest));
    } catch (const Error&) {  // out of reach, closed on nothing, or another class's lowest point: next draw
    }
  }
  Configuration out;
  out.garment_class = c;
  if (cell->gripper(1).holding()) {
    cell->hand_over(0, 1, view_point);
    out.hanging = cell->world().garments().front();
  } else {  // no regrasp closed on cloth: hung from the landmark in the air instead
    out.hanging = hw_emul::hang(flat, {k.held_landmarks[held]}, {o.gripper}, w.cloth, o.crumple_m, random.bits());
  }
  out.grasp_vertex = flat.landmarks.at(k.grasp_landmarks[held]);
  out.turn_rad = static_cast<float>(random.uniform(0, 2 * std::numbers::pi_v<float>));
  out.sensor_seed = random.bits();
  return out;
}

// Instance i of second-point class c (hw_emul_second_point_classes): as the loop holds it once the first
// desired point is grasped and the lowest point let go, lifted by that point and held up at the viewing
// point, or hung from it in the air when the lift closes on nothing.
Configuration settle_at_first_point(const HwEmulArfOptions& o, int c, int i) {
  const HwEmulArfClass& k = hw_emul_second_point_classes()[c];
  CaseRandom random(mix(mix(o.seed, static_cast<std::uint64_t>(c) + 1000), static_cast<std::uint64_t>(i)));
  const Instance g = draw_instance(o, k.garment_type, random);
  const hw_emul::Garment& flat = g.flat;
  const hw_emul::WorkcellOptions& w = g.cell;
  hw_emul::Workcell cell(g.dropped, w);
  const std::size_t held = static_cast<std::size_t>(i) % k.held_landmarks.size();
  const int first = flat.landmarks.at(k.held_landmarks[held]);
  Configuration out;
  out.garment_class = c;
  try {
    if (!cell.grasp_from_pile(0, vertex_position(cell, first), random.uniform(0, std::numbers::pi), 0.5))
      throw Error(ErrorCode::invalid_argument, "missed");
    cell.hold_up(0, o.gripper.cast<double>());
    out.hanging = cell.world().garments().front();
  } catch (const Error&) {  // out of reach or closed on nothing
    out.hanging = hw_emul::hang(flat, {k.held_landmarks[held]}, {o.gripper}, w.cloth, o.crumple_m, random.bits());
  }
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
bool visible(const Image<float>& true_depth_m, const CameraIntrinsics& camera, const Eigen::Vector3f& point) {
  if (!(point.z() > 0)) return false;
  const int u = static_cast<int>(std::lround(camera.fx * point.x() / point.z() + camera.cx));
  const int v = static_cast<int>(std::lround(camera.fy * point.y() / point.z() + camera.cy));
  for (int y = std::max(0, v - 1); y <= std::min(camera.height - 1, v + 1); ++y) {
    for (int x = std::max(0, u - 1); x <= std::min(camera.width - 1, u + 1); ++x) {
      if (std::abs(true_depth_m.at(x, y) - point.z()) < visible_within_m) return true;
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
  // The table top z = 0 in the camera frame, where hanging_view measures heights from.
  const Eigen::Vector3f up = camera_to_world.linear().transpose() * Eigen::Vector3f::UnitZ();
  engine::TablePlane table;
  table.nx = up.x(), table.ny = up.y(), table.nz = up.z();
  table.d = camera_to_world.translation().z();
  engine::ArfGarmentViews out;
  out.garment_class = g.garment_class;
  out.camera = o.camera;
  for (int v = 0; v < o.viewpoints; ++v) {
    const Eigen::Isometry3f turn = view_turn(o, g, v);
    hw_emul::Scene scene;
    scene.camera = o.camera;
    scene.camera_to_world = camera_to_world;
    hw_emul::add_table(scene, 1.6f, 1.2f);
    hw_emul::add_garment(scene, g.hanging, turn);
    hw_emul::RenderedFrame frame = hw_emul::DepthRenderer(scene).render(mix(g.sensor_seed, v), sensor);
    const Image<float> true_depth = frame.true_depth_m;
    engine::HangingView view = engine::hanging_view(hw_emul::to_rgbd_frame(std::move(frame), o.camera).depth, table,
                                                    world_to_camera * o.gripper);
    require(view.box.width > 0, ErrorCode::invalid_argument,
            "hw_emul ARF data: a hanging garment is out of the camera's view");
    out.views.push_back(std::move(view.channels));
    out.boxes.push_back(view.box);
    const Eigen::Vector3f grasp = world_to_camera * (turn * g.hanging.mesh.vertices[g.grasp_vertex]);
    out.grasp.push_back(grasp);
    out.pose.push_back(world_to_camera.linear() * (turn.linear() * pose));
    out.grasp_visible.push_back(visible(true_depth, o.camera, grasp) ? 1 : 0);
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

// Seed 002 Fig. 1c–d: held by the first desired point, the garment is grasped by the second; the two
// stretch it flat between them. For the towel the corner next to the first along a short edge, for tops
// the other shoulder, for bottoms the other waist corner (weft's reading of the figure, as above).
const std::vector<HwEmulArfClass>& hw_emul_second_point_classes() {
  static const std::vector<HwEmulArfClass> classes{
      {"towel",
       "towel",
       {"corner_a", "corner_b", "corner_c", "corner_d"},
       {"corner_b", "corner_a", "corner_d", "corner_c"}},
      {"tshirt", "tshirt", {"left_shoulder", "right_shoulder"}, {"right_shoulder", "left_shoulder"}},
      {"shirt", "shirt", {"left_shoulder", "right_shoulder"}, {"right_shoulder", "left_shoulder"}},
      {"shorts", "shorts", {"left_waist", "right_waist"}, {"right_waist", "left_waist"}},
      {"trousers", "trousers", {"left_waist", "right_waist"}, {"right_waist", "left_waist"}},
  };
  return classes;
}

const std::vector<HwEmulArfClass>& hw_emul_classes(const HwEmulArfOptions& options) {
  return options.second_point ? hw_emul_second_point_classes() : hw_emul_arf_classes();
}

ArfDataset hw_emul_hanging_garments(const HwEmulArfOptions& o) {
  require(o.instances_per_class >= 1 && o.viewpoints >= 1 && o.viewpoints <= 256 && o.threads >= 0,
          ErrorCode::invalid_argument, "hw_emul ARF data: options out of range");
  validate(o.camera);
  const Eigen::Vector3f forward = (o.camera_target - o.camera_eye).normalized();
  require(std::abs(forward.z()) < 1e-4f, ErrorCode::invalid_argument,
          "hw_emul ARF data: the camera must look level, so the gripper axis is its y axis");
  const int classes = static_cast<int>(hw_emul_classes(o).size());
  const int count = classes * o.instances_per_class;
  std::vector<engine::ArfGarmentViews> garments(static_cast<std::size_t>(count));
  const int threads = o.threads > 0 ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for_each_parallel(count, std::min(threads, count), [&](int j) {
    // Instance-major order, as synthetic_hanging_garments: a prefix of instances is a smaller data set.
    const Configuration g = o.second_point ? settle_at_first_point(o, j % classes, j / classes)
                                           : settle_at_lowest_point(o, j % classes, j / classes);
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
