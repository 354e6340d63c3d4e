// One simulation for every garment in the workcell, and the scene the sensors see.
#include "weft/hw_emul/cloth_world.hpp"

#include <algorithm>
#include <cmath>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {

// Every garment's rest shape, the simulation's rest state: a dropped garment springs back towards its sewn
// pattern, not towards the crumple it was dropped in.
TriangleMesh world_rest_mesh(const std::vector<Garment>& garments, std::vector<int>& first_particle) {
  require(!garments.empty(), ErrorCode::invalid_argument, "a cloth world needs at least one garment");
  return combined_rest_mesh(garments, first_particle);
}

}  // namespace

ClothWorld::ClothWorld(std::vector<Garment> garments, const ClothParameters& parameters)
    : garments_(std::move(garments)),
      parameters_(parameters),
      simulation_(world_rest_mesh(garments_, first_particle_), parameters) {
  require(std::isnan(parameters.table_height_m) || parameters.table_height_m == 0, ErrorCode::invalid_argument,
          "cloth world: the table's top is z = 0 (or NaN for no table)");
  std::vector<Eigen::Vector3f> now;
  for (Garment& g : garments_) {
    now.insert(now.end(), g.mesh.vertices.begin(), g.mesh.vertices.end());
    if (g.rest_vertices.empty()) g.rest_vertices = g.mesh.vertices;  // garments() hands it on
  }
  simulation_.set_positions(now);
}

int ClothWorld::garment_of(int particle) const {
  require(particle >= 0 && particle < static_cast<int>(simulation_.positions().size()), ErrorCode::invalid_argument,
          "cloth world: no particle " + std::to_string(particle));
  const auto after = std::upper_bound(first_particle_.begin(), first_particle_.end(), particle);
  return static_cast<int>(after - first_particle_.begin());
}

float ClothWorld::lowest_z(int garment_id) const {
  require(garment_id >= 1 && garment_id <= garment_count(), ErrorCode::invalid_argument,
          "cloth world: no garment " + std::to_string(garment_id));
  const auto& positions = simulation_.positions();
  const std::size_t first = static_cast<std::size_t>(first_particle_[static_cast<std::size_t>(garment_id - 1)]);
  const std::size_t end = garment_id < garment_count()
                              ? static_cast<std::size_t>(first_particle_[static_cast<std::size_t>(garment_id)])
                              : positions.size();
  float lowest = INFINITY;
  for (std::size_t i = first; i < end; ++i) lowest = std::min(lowest, positions[i].z());
  return lowest;
}

int ClothWorld::particle(int garment_id, const std::string& landmark) const {
  require(garment_id >= 1 && garment_id <= garment_count(), ErrorCode::invalid_argument,
          "cloth world: no garment " + std::to_string(garment_id));
  const Garment& g = garments_[static_cast<std::size_t>(garment_id - 1)];
  const auto it = g.landmarks.find(landmark);
  require(it != g.landmarks.end(), ErrorCode::invalid_argument,
          "cloth world: the " + std::string(to_string(g.type)) + " has no landmark '" + landmark + "'");
  return first_particle_[static_cast<std::size_t>(garment_id - 1)] + it->second;
}

int ClothWorld::add_prop(const std::string& name, const Capsule& capsule) {
  props_.push_back({name, simulation_.add_collider(capsule)});
  return static_cast<int>(props_.size()) - 1;
}

void ClothWorld::move_prop(int prop, const Capsule& capsule) {
  require(prop >= 0 && prop < static_cast<int>(props_.size()), ErrorCode::invalid_argument,
          "cloth world: no prop " + std::to_string(prop));
  simulation_.move_collider(props_[static_cast<std::size_t>(prop)].collider, capsule);
}

void ClothWorld::step(int frames) {
  for (int f = 0; f < frames; ++f) simulation_.step();
}

void ClothWorld::settle(int max_frames) { simulation_.step_until_settled(0.01f, max_frames); }

std::vector<Garment> ClothWorld::garments() const {
  std::vector<Garment> now = garments_;
  for (std::size_t g = 0; g < now.size(); ++g) {
    for (std::size_t v = 0; v < now[g].mesh.vertices.size(); ++v) {
      now[g].mesh.vertices[v] = simulation_.positions()[static_cast<std::size_t>(first_particle_[g]) + v];
    }
  }
  return now;
}

Scene ClothWorld::scene(const CameraIntrinsics& camera, const Eigen::Isometry3f& camera_to_world) const {
  Scene scene;
  scene.name = "workcell";
  scene.camera = camera;
  scene.camera_to_world = camera_to_world;
  if (!std::isnan(parameters_.table_height_m)) add_table(scene, 1.6f, 1.2f);
  for (const Garment& g : garments()) add_garment(scene, g, Eigen::Isometry3f::Identity());
  for (const Prop& p : props_)
    add_capsule(scene, simulation_.colliders()[static_cast<std::size_t>(p.collider)], p.colour);
  return scene;
}

int add_hook(ClothWorld& world, const Eigen::Vector3f& wall_point, float length_m) {
  return world.add_prop("hook", {wall_point, wall_point + Eigen::Vector3f(0, length_m, 0.01f), 0.006f});
}

int add_hat_stand(ClothWorld& world, const Eigen::Vector3f& foot, float height_m) {
  const Eigen::Vector3f top = foot + Eigen::Vector3f(0, 0, height_m);
  const int pole = world.add_prop("hat_stand_pole", {foot, top, 0.015f});
  world.add_prop("hat_stand_knob", {top, top, 0.035f});
  return pole;
}

}  // namespace weft::hw_emul
