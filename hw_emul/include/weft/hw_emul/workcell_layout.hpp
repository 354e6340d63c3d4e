// Where things are on the workcell's table (seed 002 §VII: a table with the pile and a free area for
// spreading and folding): the pile on the left, in reach of the picking arm, the folding area on the right,
// and the base camera high enough to see both, so that a garment laid on the free area is seen alone.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft::hw_emul {

// The view camera's intrinsics (Kinect v1's depth stream at 320 × 240).
inline constexpr CameraIntrinsics view_camera_intrinsics{262.5, 262.5, 159.5, 119.5, 320, 240};

struct WorkcellLayout {
  Eigen::Vector2d pile_centre{-0.45, 0.2};  // a pile is placed centred here (world x, y; the table is 1.6 × 1.2 m)
  // stretch_and_lay_flat lays a garment centred on x = laying_x, from y = laying_far_y back towards the robot.
  double laying_x = 0.3;
  double laying_far_y = 0.3;
  // The folding area the engine is told of: the table right of the pile's side, as far as the camera sees.
  Eigen::AlignedBox2d folding_area{Eigen::Vector2d(-0.12, -0.5), Eigen::Vector2d(0.8, 0.6)};
  // The Kinect-like base camera (640 × 480, 525 px focal length): from 1.35 m it sees the whole 1.6 m width
  // of the table, both the pile and the folding area (from 0.9 m it saw 1.15 m across: one or the other).
  Eigen::Vector3f camera_eye{0.05f, -0.35f, 1.35f};
  Eigen::Vector3f camera_target{0.05f, 0.05f, 0};
  // Where a garment is held up to be seen hanging (seed 002 §IV), between the arms and as high as both reach,
  // and the level camera at the robot base that sees it (Kinect v1 at 320 × 240, fx 262.5): 1.3 m in front
  // of it, the camera's 49° vertical field spans the table top to the gripper.
  Eigen::Vector3d viewing_point{0.1, -0.2, 1.15};
  Eigen::Vector3f view_camera_eye{0.1f, -1.5f, 0.6f};
  Eigen::Vector3f view_camera_target{0.1f, -0.2f, 0.6f};
  CameraIntrinsics view_camera = view_camera_intrinsics;
};

// Seed 004 §V-B's workcell: the cap is dropped in the middle of the table and held up before a Kinect
// (640 × 480) that sees its opening. The paper's Kinect looks down at 45° on a cap held with its opening
// sideways; hw_emul's cap hangs opening down from its grasp, so the camera looks up at it from 30° below.
WorkcellLayout coat_check_layout();

// `garments` (a pile settled on the table, e.g. from drop_and_crumple) shifted across the table so that
// their bounding box is centred on the layout's pile centre: the physics of a pile on a level table does
// not depend on where it lies.
std::vector<Garment> on_pile_area(std::vector<Garment> garments, const WorkcellLayout& layout = {});

}  // namespace weft::hw_emul
