// A parallel-jaw gripper on a KinematicArm, acting on the ClothWorld: closing grasps exactly the cloth
// particles that lie between the jaws and attaches them to the gripper in the XPBD simulation; moving the
// arm drags them along. Its jaw pads are the tactile sensor (seed 003 §V fitted tactile sensors to them).
#pragma once

#include <vector>

#include "weft/engine/robot/gripper.hpp"
#include "weft/engine/robot/robot_clock.hpp"
#include "weft/engine/robot/tactile_sensor.hpp"
#include "weft/hw_emul/action_durations.hpp"
#include "weft/hw_emul/cloth_world.hpp"
#include "weft/hw_emul/fault_injector.hpp"
#include "weft/hw_emul/kinematic_arm.hpp"

namespace weft::hw_emul {

// In the tool frame: the jaws close along x, the fingers run from z = −finger_length_m to the fingertips at
// z = 0, and they are finger_width_m wide along y.
struct JawGeometry {
  float max_opening_m = 0.08f;  // seed 003 §IV-B's 8 cm gripper
  float finger_length_m = 0.04f;
  float finger_width_m = 0.02f;
  float double_pick_reach_m = 0.06f;  // how far a double-pick fault reaches for a second garment's cloth
  float max_step_m = 0.01f;           // the held cloth follows a motion in steps of at most this much
  float max_step_rad = 0.087f;        // … and this much rotation (5°), one simulation frame each
};

class JawGripper final : public engine::Gripper, public engine::TactileSensor {
 public:
  // Becomes `arm`'s follower. World, arm and clock must outlive the gripper; `faults` is optional.
  JawGripper(ClothWorld& world, KinematicArm& arm, engine::SimulatedClock& clock, FaultInjector* faults = nullptr,
             const JawGeometry& geometry = {}, const ActionDurations& durations = {});

  double max_opening_m() const override { return geometry_.max_opening_m; }
  double opening_m() const override { return opening_m_; }
  void open() override;
  bool close() override;
  bool holding() const override { return !held_.empty(); }
  engine::TactileReading read() const override;

  // hw_emul's truth, not the engine's Gripper: the ids of the garments and the particles between the jaws.
  std::vector<int> held_objects() const;
  const std::vector<int>& held_particles() const { return held_; }

 private:
  bool falls_free(const std::vector<int>& released) const;
  struct Held {
    int particle;
    Eigen::Vector3f offset;  // in the tool frame, where the particle was when the jaws closed
  };
  void follow(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, bool motion_ends);
  void hold(const std::vector<int>& particles, const Eigen::Isometry3f& tool);
  std::vector<int> between_jaws(const Eigen::Isometry3f& tool) const;
  std::vector<int> second_garment_near(const Eigen::Isometry3f& tool, const std::vector<int>& taken) const;

  ClothWorld* world_;
  KinematicArm* arm_;
  engine::SimulatedClock* clock_;
  FaultInjector* faults_;
  JawGeometry geometry_;
  ActionDurations durations_;
  double opening_m_;
  std::vector<int> held_;
  std::vector<Held> grip_;
  bool slip_pending_ = false;
};

}  // namespace weft::hw_emul
