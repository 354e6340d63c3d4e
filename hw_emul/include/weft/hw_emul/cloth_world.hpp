// The workcell's physical state: all garments in one XPBD simulation (so they collide with each other), the
// table, and rigid props (hooks, a hat-stand, a brush) as capsule colliders. Grippers, the range sensor and
// the cameras act on it and observe it.
#pragma once

#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/hw_emul/cloth_simulation.hpp"
#include "weft/hw_emul/garment.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {

struct Prop {
  std::string name;  // "hook", "hat_stand_pole", ...
  int collider = 0;  // index into the simulation's colliders
  Eigen::Vector3f colour{0.35f, 0.35f, 0.38f};
};

class ClothWorld {
 public:
  // `garments` have their meshes in the world frame already; ids are 1.. in this order.
  explicit ClothWorld(std::vector<Garment> garments, const ClothParameters& parameters = {});

  ClothSimulation& simulation() { return simulation_; }
  const ClothSimulation& simulation() const { return simulation_; }
  const ClothParameters& parameters() const { return parameters_; }
  int garment_count() const { return static_cast<int>(garments_.size()); }
  int garment_of(int particle) const;  // 1.. ; throws weft::Error for a particle that does not exist
  int particle(int garment_id, const std::string& landmark) const;  // a landmark's particle index
  float lowest_z(int garment_id) const;  // its lowest particle's height now (the table's top is z = 0)

  int add_prop(const std::string& name, const Capsule& capsule);  // returns its index in props()
  void move_prop(int prop, const Capsule& capsule);
  const std::vector<Prop>& props() const { return props_; }

  void step(int frames);
  void settle(int max_frames = 360);  // until every particle is slower than 1 cm/s

  std::vector<Garment> garments() const;  // current, world-frame shapes
  // The table, the props and the garments as they are now, seen by a camera at `camera_to_world`.
  Scene scene(const CameraIntrinsics& camera, const Eigen::Isometry3f& camera_to_world) const;

 private:
  std::vector<Garment> garments_;
  std::vector<int> first_particle_;
  ClothParameters parameters_;
  ClothSimulation simulation_;
  std::vector<Prop> props_;
};

// Props of seed 004's coat check: a wall hook (a short bar sticking out along +y from `wall_point`) and a
// hat-stand (a pole from the floor point `foot` up to `height_m`, with a knob on top).
int add_hook(ClothWorld& world, const Eigen::Vector3f& wall_point, float length_m = 0.08f);
int add_hat_stand(ClothWorld& world, const Eigen::Vector3f& foot, float height_m = 1.2f);

}  // namespace weft::hw_emul
