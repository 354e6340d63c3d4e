// ARF data from hw_emul (seed 002 §IV, §VII-B): hw_emul's garments (towel, T-shirt, shirt, shorts,
// trousers) held by each of their possible lowest points (Fig. 3c), or, for the second forest, by their
// first desired point, and rendered by the Embree depth camera from |V| rotations of the garment about the
// gripper's vertical axis, with the class, the desired grasp point g(v), its visibility and the pose p(v)
// in every view.
//
// Each garment comes to hang the way the robot loop brings it there (engine/src/tasks/robot_loop.cpp), in a
// workcell of its own with the loop's jaw grippers: dropped crumpled on the table, picked, held up at the
// viewing point and, for the lowest point, regrasped there by the other arm. Views are taken as the loop
// takes them: the same view camera and place, the garment cut out of the frame by the same
// engine::hanging_view; the camera stays fixed and the gripper turns the garment, here rigidly (the settled
// shape turned by v·2π/|V| about the vertical through the gripper; the swing a real turn causes is not
// simulated).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/hw_emul/workcell_layout.hpp"

namespace weft::harness {

struct HwEmulArfOptions {
  int instances_per_class = 4;  // settled garments per class; the held point alternates between symmetric ones
  int viewpoints = 8;
  // The robot loop's viewing set-up (hw_emul::WorkcellLayout): the view camera at the robot base, level,
  // looking at the garment held up at the viewing point over the table (§IV: "the camera that is located at
  // the robot base"). Its image y is the world's down, so the gripper axis is the camera's y axis. A garment
  // longer than the gripper's height lies partly on the table, as it does in the loop.
  CameraIntrinsics camera = hw_emul::view_camera_intrinsics;
  Eigen::Vector3f camera_eye = hw_emul::WorkcellLayout{}.view_camera_eye;
  Eigen::Vector3f camera_target = hw_emul::WorkcellLayout{}.view_camera_target;
  Eigen::Vector3f gripper = hw_emul::WorkcellLayout{}.viewing_point.cast<float>();  // world frame, z up
  float vertex_spacing_m = 0.03f;  // cloth mesh resolution (settle cost grows with the vertex count)
  float crumple_m = 0.03f;         // amplitude of the start's bumps (hw_emul::hang)
  bool sensor_noise = true;        // hw_emul's Kinect model (axial noise, quantization, shadows)
  std::uint64_t seed = 1;          // garment proportions, size, material, bumps, turn and sensor noise
  int threads = 0;                 // settles run in parallel; 0: every core. The data do not depend on it
  // false: held by a lowest point, hw_emul_arf_classes(); true: held by the first desired point, with the
  // second as the grasp point, hw_emul_second_point_classes().
  bool second_point = false;
};

// Which hw_emul landmark holds the garment and which one is the desired grasp point, per class.
struct HwEmulArfClass {
  std::string name;                          // as arf_class_names()
  std::string garment_type;                  // hw_emul::GarmentType name
  std::vector<std::string> held_landmarks;   // the lowest point and its symmetric ones (Fig. 3c)
  std::vector<std::string> grasp_landmarks;  // the desired grasp point for each held landmark
};
const std::vector<HwEmulArfClass>& hw_emul_arf_classes();
// Held by the first desired point, one class per garment type (its name), the second desired point.
const std::vector<HwEmulArfClass>& hw_emul_second_point_classes();
// The classes `options` draws from.
const std::vector<HwEmulArfClass>& hw_emul_classes(const HwEmulArfOptions& options);

// Deterministic for a seed at any thread count. Throws weft::Error(invalid_argument) for bad options.
ArfDataset hw_emul_hanging_garments(const HwEmulArfOptions& options);

}  // namespace weft::harness
