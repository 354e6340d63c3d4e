// Arms as real kinematic chains (Orocos KDL): standard Denavit–Hartenberg joints with limits, forward
// kinematics, inverse kinematics that only accepts solutions within the limits, and motion that advances
// the simulated robot clock. A follower (the gripper) is told how the tool moved, so held cloth follows it.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "weft/engine/robot/arm.hpp"
#include "weft/engine/robot/robot_clock.hpp"
#include "weft/hw_emul/fault_injector.hpp"

namespace weft::hw_emul {

struct ArmJoint {  // a revolute joint about z, then the standard DH link (a, α, d, θ offset)
  double a_m = 0, alpha_rad = 0, d_m = 0, theta_offset_rad = 0;
  engine::JointLimits limits;
};

struct ArmModel {
  std::string name;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // the chain's base in the world frame
  std::vector<ArmJoint> joints;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // flange → the gripper's tool frame (fingertips)
  Eigen::VectorXd home;                                    // joints at start, within the limits
};

// A 7-DoF Barrett WAM (the arm of seed 000 §7), from Barrett's published DH table and joint ranges.
ArmModel wam_arm(const Eigen::Isometry3d& base);
// A 6-DoF arm with the proportions and joint ranges of a Motoman MA1400, one of the two arms of seed 002's
// dual-arm robot (values rounded from the manufacturer's sheet).
ArmModel motoman_arm(const std::string& name, const Eigen::Isometry3d& base);

class KinematicArm final : public engine::Arm {
 public:
  // `clock` must outlive the arm; `faults` (optional) injects IK failures.
  KinematicArm(ArmModel model, engine::SimulatedClock& clock, FaultInjector* faults = nullptr);
  ~KinematicArm() override;
  KinematicArm(const KinematicArm&) = delete;
  KinematicArm& operator=(const KinematicArm&) = delete;

  std::string name() const override { return model_.name; }
  std::vector<engine::JointLimits> joint_limits() const override;
  Eigen::VectorXd joints() const override { return joints_; }
  Eigen::Isometry3d forward_kinematics(const Eigen::VectorXd& joints) const override;
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& pose) const override;
  void move_to(const Eigen::Isometry3d& pose, double duration_s) override;  // a motion of one waypoint
  // One waypoint of a motion of several (the workcell's 5 cm steps). Only the first draws an IK fault, since
  // a planner that found the motion does not fail part way along it (a pose out of reach still throws); the
  // follower hears whether it is the last, after which held cloth catches up with the stopped tool.
  struct Waypoint {
    bool first = true, last = true;
  };
  void move_through(const Eigen::Isometry3d& pose, double duration_s, Waypoint waypoint);
  void rotate_gripper(double angle_rad, double duration_s) override;

  using Follower = std::function<void(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, bool motion_ends)>;
  void set_follower(Follower follower) { follower_ = std::move(follower); }

 private:
  std::optional<Eigen::VectorXd> solve_ik(const Eigen::Isometry3d& pose) const;  // KDL, no fault drawn
  void go(const Eigen::VectorXd& joints, double duration_s, const std::string& action, bool motion_ends = true);
  bool within_limits(const Eigen::VectorXd& joints) const;

  struct Kdl;
  ArmModel model_;
  std::unique_ptr<Kdl> kdl_;
  engine::SimulatedClock* clock_;
  FaultInjector* faults_;
  Eigen::VectorXd joints_;
  Follower follower_;
};

// Seed 002's robot: two Motoman arms side by side behind the table's near edge, facing across it.
struct DualArmRobot {
  std::unique_ptr<KinematicArm> left, right;
};
DualArmRobot make_dual_arm_robot(engine::SimulatedClock& clock, FaultInjector* faults = nullptr);
// A single WAM arm at the table's near edge.
std::unique_ptr<KinematicArm> make_single_arm(engine::SimulatedClock& clock, FaultInjector* faults = nullptr);

}  // namespace weft::hw_emul
