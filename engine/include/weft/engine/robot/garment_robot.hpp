// The engine's view of a whole garment-handling workcell (seed 002 §VII): its arms, grippers, table camera
// and robot clock, and the composite motions the papers time. hw_emul's Workcell implements it, so the
// robot loop (robot_loop.hpp) drives an emulated or a real robot alike.
#pragma once

#include <Eigen/Geometry>

#include "weft/engine/robot/arm.hpp"
#include "weft/engine/robot/gripper.hpp"
#include "weft/engine/robot/rgbd_camera.hpp"
#include "weft/engine/robot/robot_clock.hpp"

namespace weft::engine {

class GarmentRobot {
 public:
  virtual ~GarmentRobot() = default;
  virtual int arm_count() const = 0;
  virtual Arm& arm(int i) = 0;  // weft::Error for an arm that does not exist, as gripper()
  virtual Gripper& gripper(int i) = 0;
  virtual SimulatedClock& clock() = 0;
  // The fixed camera over the table and where it is (camera frame x right, y down, z forward → world).
  virtual RgbdCamera& table_camera() = 0;
  virtual Eigen::Isometry3d table_camera_pose() = 0;
  // The free part of the table (world x, y) where stretch_and_lay_flat lays a garment, in the table
  // camera's view and clear of the pile: perception of the laid garment looks only there.
  virtual Eigen::AlignedBox2d folding_area() = 0;
  // Seed 002 §IV: the level camera at the robot base that sees a garment held up at viewing_point()
  // (world), and where that camera is.
  virtual RgbdCamera& view_camera() = 0;
  virtual Eigen::Isometry3d view_camera_pose() = 0;
  virtual Eigen::Vector3d viewing_point() = 0;

  // Each motion below charges the clock its duration; a pose the arm cannot reach (or an IK failure) throws
  // weft::Error and leaves the arm where the motion stopped.
  // Seed 002 §III: approach above `point`, descend, close, lift by `lift_m`. Returns whether cloth is held.
  virtual bool grasp_from_pile(int arm, const Eigen::Vector3d& point, double jaw_yaw_rad, double lift_m) = 0;
  // Seed 002 §IV: open, move to `pose` (a hanging garment's desired grasp point), close.
  virtual bool regrasp(int arm, const Eigen::Isometry3d& pose) = 0;
  // Seed 002 Fig. 1a–b: `arm` carries the garment it holds to `point` (world) and lets it hang still.
  virtual void hold_up(int arm, const Eigen::Vector3d& point) = 0;
  // Seed 002 Fig. 1b–c: `from_arm` lets go of a garment that `to_arm` holds too and draws back, and `to_arm`
  // carries it to `hold_point` (world), so the garment hangs from `to_arm` alone.
  virtual void hand_over(int from_arm, int to_arm, const Eigen::Vector3d& hold_point) = 0;
  // Turns the held garment about the gripper axis to show the camera another side.
  virtual void rotate_for_viewpoint(int arm, double angle_rad) = 0;
  // With both arms holding: stretch the garment `width_m` wide at `height_m`, lay it flat and let go.
  virtual void stretch_and_lay_flat(double width_m, double height_m) = 0;
  // Seed 002 §V, eq. (10): a brush stroke on the table from `from` to `to` while the other arm presses the
  // cloth onto the table at `hold`, so the stroke spreads the garment instead of dragging it along.
  virtual void spreading_step(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& hold) = 0;
  // Seed 002 §VI: every holding arm takes its grasped point across the fold line to its mirror image.
  virtual void fold(const Eigen::Vector2d& line_point, const Eigen::Vector2d& line_direction) = 0;
};

// A tool pose with the fingers pointing straight down (tool z = world −z) at `point` and the jaws closing
// along the table direction at `jaw_yaw_rad` from x.
Eigen::Isometry3d pointing_down(const Eigen::Vector3d& point, double jaw_yaw_rad);

}  // namespace weft::engine
