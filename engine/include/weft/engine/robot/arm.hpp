// The engine's view of a robot arm: joint limits, forward and inverse kinematics, reachability, and motion
// that takes robot time. Real arms or hw_emul's kinematic chains implement it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace weft::engine {

struct JointLimits {
  double lower_rad = 0;
  double upper_rad = 0;
};

// Poses are the gripper's tool frame in the world frame (x, y on the table, z up; metres). The tool frame's
// z axis points out of the gripper along its fingers; its x axis is the direction the jaws close along.
class Arm {
 public:
  virtual ~Arm() = default;
  virtual std::string name() const = 0;
  virtual std::vector<JointLimits> joint_limits() const = 0;
  virtual Eigen::VectorXd joints() const = 0;
  // Throws weft::Error for a joint vector of the wrong size or outside the limits.
  virtual Eigen::Isometry3d forward_kinematics(const Eigen::VectorXd& joints) const = 0;
  // Joints within the limits that put the tool at `pose`, or nothing when there are none.
  virtual std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& pose) const = 0;
  bool reachable(const Eigen::Isometry3d& pose) const { return inverse_kinematics(pose).has_value(); }
  // Moves the tool to `pose` in `duration_s` of robot time. Throws weft::Error when it is not reachable.
  virtual void move_to(const Eigen::Isometry3d& pose, double duration_s) = 0;
  // Turns the last joint (the rotation about the gripper axis that shows a held garment from other
  // viewpoints) by `angle_rad`. Throws weft::Error when that leaves the joint's limits.
  virtual void rotate_gripper(double angle_rad, double duration_s) = 0;

  Eigen::Isometry3d tool_pose() const { return forward_kinematics(joints()); }
};

}  // namespace weft::engine
