// Named scenes: garments spread flat (as in seed 002 §VI before folding), dropped into a pile, or hanging
// from grippers and hooks, shaped by the cloth simulation.
#include "weft/hw_emul/named_scenes.hpp"

#include <cmath>
#include <random>

#include "weft/core/error.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"

namespace weft::hw_emul {
namespace {

CameraIntrinsics kinect() { return CameraIntrinsics{525, 525, 319.5, 239.5, 640, 480}; }

// A garment spread front-up on the table, turned by a seeded angle, seen from 0.9 m above at a slight tilt.
Scene spread_on_table(const char* name, GarmentType type, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  Scene scene;
  scene.name = name;
  scene.camera = kinect();
  add_table(scene, 1.6f, 1.2f);
  const Garment garment = make_garment(type, random());
  float min_y = INFINITY, max_y = -INFINITY;
  for (const auto& v : garment.mesh.vertices) min_y = std::min(min_y, v.y()), max_y = std::max(max_y, v.y());
  const float yaw = (static_cast<float>(random() % 2001) / 1000.0f - 1.0f) * 0.26f;  // within ±15°
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.rotate(Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()));
  pose.translate(Eigen::Vector3f(0, -0.5f * (min_y + max_y), 0.004f));  // just above the table
  add_garment(scene, garment, pose);
  scene.camera_to_world = look_at({0, -0.30f, 0.90f}, {0, 0, 0}, {0, 1, 0});
  return scene;
}

// A cap held upside down by a gripper at its crown, its opening facing down, seen from slightly below the
// rim so the opening's boundary shows (seed 004's coat-check setting). Rigid: the cap keeps its made shape.
Scene cap_hanging(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  Scene scene;
  scene.name = "cap-hanging";
  scene.camera = kinect();
  const Garment cap = make_garment(GarmentType::cap, random());
  float top = -INFINITY;
  for (const auto& v : cap.mesh.vertices) top = std::max(top, v.z());
  const float tilt = (static_cast<float>(random() % 2001) / 1000.0f - 1.0f) * 0.17f;  // within ±10°
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.translate(Eigen::Vector3f(0, 0, 1.0f));
  pose.rotate(Eigen::AngleAxisf(tilt, Eigen::Vector3f::UnitX()));
  add_garment(scene, cap, pose);
  add_box(scene, {0, 0, 1.0f + top + 0.03f}, {0.02f, 0.05f, 0.03f}, {0.3f, 0.3f, 0.32f});  // the gripper
  scene.camera_to_world = look_at({0, -0.75f, 0.80f}, {0, 0, 1.02f}, {0, 0, 1});
  return scene;
}

// Three garments dropped crumpled onto each other, seen from above: seed 002 §III's starting point.
Scene pile(std::uint64_t seed) {
  std::mt19937_64 random(seed);
  Scene scene;
  scene.name = "pile-3";
  scene.camera = kinect();
  add_table(scene, 1.6f, 1.2f);
  const GarmentType types[] = {GarmentType::tshirt, GarmentType::towel, GarmentType::shorts, GarmentType::sweater};
  std::vector<Garment> garments;
  for (int i = 0; i < 3; ++i) garments.push_back(make_garment(types[(seed + i) % 4], random()));
  for (const Garment& g : drop_and_crumple(garments, random())) add_garment(scene, g, Eigen::Isometry3f::Identity());
  scene.camera_to_world = look_at({0, -0.25f, 0.85f}, {0, 0, 0}, {0, 1, 0});
  return scene;
}

// A garment hanging under gravity from grippers, seen from the side at 1 m (seed 002 §IV's unfolding view).
Scene hanging(const char* name, GarmentType type, const std::vector<std::string>& grasped, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  Scene scene;
  scene.name = name;
  scene.camera = kinect();
  const Garment garment = make_garment(type, random());
  std::vector<Eigen::Vector3f> grippers;
  for (std::size_t k = 0; k < grasped.size(); ++k) grippers.emplace_back(0.06f * static_cast<float>(k), 0, 1.3f);
  add_garment(scene, hang(garment, grasped, grippers), Eigen::Isometry3f::Identity());
  for (const auto& g : grippers)
    add_box(scene, g + Eigen::Vector3f(0, 0, 0.03f), {0.02f, 0.02f, 0.03f}, {0.3f, 0.3f, 0.32f});
  scene.camera_to_world = look_at({0, -1.1f, 1.0f}, {0, 0, 0.95f}, {0, 0, 1});
  return scene;
}

}  // namespace

std::vector<NamedScene> named_scenes() {
  return {
      {"towel-spread", "a towel spread flat on the table, seen from above"},
      {"tshirt-table", "a T-shirt spread flat on the table, seen from above"},
      {"cap-hanging", "a knit cap held by its crown, opening down (rigid shape)"},
      {"pile-3", "three garments dropped crumpled into a pile on the table"},
      {"shirt-hook", "a shirt hanging by its collar from a hook"},
      {"sweater-hanging", "a sweater held by one sleeve end, hanging under gravity"},
  };
}

Scene make_named_scene(const std::string& name, std::uint64_t seed) {
  if (name == "towel-spread") return spread_on_table("towel-spread", GarmentType::towel, seed);
  if (name == "tshirt-table") return spread_on_table("tshirt-table", GarmentType::tshirt, seed);
  if (name == "cap-hanging") return cap_hanging(seed);
  if (name == "pile-3") return pile(seed);
  if (name == "shirt-hook") return hanging("shirt-hook", GarmentType::shirt, {"left_neck", "right_neck"}, seed);
  if (name == "sweater-hanging") return hanging("sweater-hanging", GarmentType::sweater, {"right_sleeve_end"}, seed);
  std::string known;
  for (const NamedScene& s : named_scenes()) known += (known.empty() ? "" : ", ") + s.name;
  throw Error(ErrorCode::invalid_argument, "unknown scene '" + name + "' (known: " + known + ")");
}

}  // namespace weft::hw_emul
