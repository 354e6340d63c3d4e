// The emulated workcell of seed 002: a dual-arm robot (or a single arm) with jaw grippers, IR range sensors
// and wrist cameras, a base camera over the table, a level view camera at the robot base, the cloth world, the
// simulated clock and the fault injector. Its composite actions are the robot motions the papers time: each charges the
// clock the duration of ActionDurations, split over its motions.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "weft/engine/robot/garment_robot.hpp"
#include "weft/engine/robot/robot_clock.hpp"
#include "weft/hw_emul/action_durations.hpp"
#include "weft/hw_emul/cloth_world.hpp"
#include "weft/hw_emul/fault_injector.hpp"
#include "weft/hw_emul/ir_range_sensor.hpp"
#include "weft/hw_emul/jaw_gripper.hpp"
#include "weft/hw_emul/kinematic_arm.hpp"
#include "weft/hw_emul/workcell_camera.hpp"
#include "weft/hw_emul/workcell_layout.hpp"

namespace weft::hw_emul {

// hw_emul's truth about a lay-flat, which the engine never sees: the landmark nearest each gripper's
// fingertips when it let go, and how far it was.
struct LaidGrasp {
  std::string landmark;
  double distance_m = 0;
};

// hw_emul's truth about a grasp that closed on cloth, kept for the trials' diagnosis (never the loop's).
struct GraspTruth {
  double robot_s = 0;  // the clock when the jaws closed
  int arm = 0;
  LaidGrasp nearest;  // the held garment's landmark nearest the fingertips
};

// hw_emul's truth about a garment held up (hold_up): how many garments came up together, in the jaws or
// hanging clear of the table on what they hold. Seed 002 §VII-B counts a pick-up only when it lifted one.
struct LiftTruth {
  double robot_s = 0;  // the clock when the garment hung at the point
  int arm = 0;
  int garments = 0;
};

struct WorkcellOptions {
  std::uint64_t seed = 0;  // sensor noise and faults
  bool dual_arm = true;    // false: one WAM arm
  FaultRates faults;
  ActionDurations durations;
  ClothParameters cloth;
  WorkcellLayout layout;  // where the pile, the folding area and the base camera are
  // Physics frames (60 a second) the garments settle before the robot looks: a dropped pile still slumps by
  // centimetres in its first second. 0 for a caller that adds props first and settles itself.
  int rest_frames = 120;
};

class Workcell final : public engine::GarmentRobot {
 public:
  // `garments` are in the world frame (e.g. from drop_and_crumple).
  Workcell(std::vector<Garment> garments, const WorkcellOptions& options = {});

  engine::SimulatedClock& clock() override { return clock_; }
  ClothWorld& world() { return world_; }
  FaultInjector& faults() { return faults_; }
  const ActionDurations& durations() const { return options_.durations; }
  int arm_count() const override { return static_cast<int>(arms_.size()); }
  KinematicArm& arm(int i) override;
  JawGripper& gripper(int i) override;
  EmulatedRangeSensor& range_sensor(int i);
  WorkcellCamera& wrist_camera(int i);
  WorkcellCamera& base_camera() { return *base_camera_; }
  engine::RgbdCamera& table_camera() override { return *base_camera_; }
  Eigen::Isometry3d table_camera_pose() override { return base_camera_->pose().cast<double>(); }
  Eigen::AlignedBox2d folding_area() override { return options_.layout.folding_area; }
  engine::RgbdCamera& view_camera() override { return *view_camera_; }
  Eigen::Isometry3d view_camera_pose() override { return view_camera_->pose().cast<double>(); }
  Eigen::Vector3d viewing_point() override { return options_.layout.viewing_point; }

  // A tool pose with the fingers pointing straight down at `point` and the jaws closing along the
  // table direction at `jaw_yaw_rad` from x.
  static Eigen::Isometry3d pointing_down(const Eigen::Vector3d& point, double jaw_yaw_rad);

  // Seed 002 §III: approach above `point`, descend, close, lift by `lift_m`. Returns whether cloth is held.
  bool grasp_from_pile(int arm, const Eigen::Vector3d& point, double jaw_yaw_rad, double lift_m = 0.6) override;
  // Seed 002 §IV: a regrasp of a hanging garment with the open gripper at `pose`.
  bool regrasp(int arm, const Eigen::Isometry3d& pose) override;
  // Seed 002 Fig. 1a–b: one free move of `arm` to `point`, then the garment settles hanging from it.
  void hold_up(int arm, const Eigen::Vector3d& point) override;
  // Seed 002 Fig. 1b–c: `from_arm` opens and draws back 10 cm up and 25 cm aside while `to_arm` carries the
  // garment to `hold_point`, in one free move; then the garment settles, hanging from `to_arm`.
  void hand_over(int from_arm, int to_arm, const Eigen::Vector3d& hold_point) override;
  // Turns the held garment about the gripper axis to show the cameras another side.
  void rotate_for_viewpoint(int arm, double angle_rad) override;
  // Seed 003 §V / seed 002 Fig. 1e–f: with both arms holding, lift the grippers to `height_m` `width_m`
  // apart so the garment hangs stretched between them, then lay it flat on the folding area (the layout's
  // laying_x, from laying_far_y towards the robot) and let go.
  void stretch_and_lay_flat(double width_m, double height_m = 0.6) override;
  // Per arm, what it held at the last lay-flat (empty before any).
  const std::vector<LaidGrasp>& laid_between() const { return laid_between_; }
  // Every grasp and regrasp that closed on cloth, in order.
  const std::vector<GraspTruth>& grasp_log() const { return grasp_log_; }
  // Every hold-up, in order: the garments the arm lifted.
  const std::vector<LiftTruth>& lift_log() const { return lift_log_; }
  // Seed 002 §V: sweep a brush (a capsule lying on the table) from `from` to `to`, the cloth within the
  // closed fingertips' reach of `hold` pressed still on the table for the stroke.
  void spreading_step(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& hold) override;
  // Seed 002 §VI: a g-fold. Every holding arm moves its grasped point along a triangle to its mirror image
  // across the fold line (a point and a direction on the table) and holds it there; open the grippers next.
  void fold(const Eigen::Vector2d& line_point, const Eigen::Vector2d& line_direction) override;

 private:
  std::size_t index(int arm) const;  // throws weft::Error for an arm that does not exist
  LaidGrasp nearest_landmark(int arm);
  int garments_lifted(int arm) const;  // held by the arm's jaws, or off the table entirely
  bool close_and_log(int arm);         // closes the jaws; a grasp that holds cloth goes into grasp_log_
  void move_arms(const std::vector<int>& arms, const std::vector<Eigen::Isometry3d>& targets, double duration_s);

  WorkcellOptions options_;
  engine::SimulatedClock clock_;
  FaultInjector faults_;
  ClothWorld world_;
  std::vector<std::unique_ptr<KinematicArm>> arms_;
  std::vector<std::unique_ptr<JawGripper>> grippers_;
  std::vector<std::unique_ptr<EmulatedRangeSensor>> range_sensors_;
  std::vector<std::unique_ptr<WorkcellCamera>> wrist_cameras_;
  std::unique_ptr<WorkcellCamera> base_camera_;
  std::unique_ptr<WorkcellCamera> view_camera_;
  int brush_ = -1;
  std::vector<LaidGrasp> laid_between_;
  std::vector<GraspTruth> grasp_log_;
  std::vector<LiftTruth> lift_log_;
};

}  // namespace weft::hw_emul
