// ARF data from hw_emul (seed 002 §IV, §VII-B): hw_emul's garments (towel, T-shirt, shirt, shorts,
// trousers) held by each of their possible lowest points (Fig. 3c), hung under gravity with the XPBD cloth,
// and rendered by the Embree depth camera from |V| rotations of the garment about the gripper's vertical
// axis, with the class, the desired grasp point g(v), its visibility and the pose p(v) in every view.
//
// Views are taken as the robot loop takes them (engine/src/robot_loop.cpp): the camera stays fixed and the
// gripper turns the garment, here rigidly (the settled shape turned by v·2π/|V| about the vertical through
// the gripper; the swing a real turn causes is not simulated). One settle per garment instance and held
// point; the start is bent by seeded bumps so each hangs with its own folds.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/camera.hpp"
#include "weft/harness/arf/arf_dataset.hpp"

namespace weft::harness {

struct HwEmulArfOptions {
  int instances_per_class = 4;  // settled garments per class; the held point alternates between symmetric ones
  int viewpoints = 8;
  // Kinect v1 intrinsics (fx 525 at 640×480) scaled to 320×240: a hanging garment is 80–180 pixels tall.
  CameraIntrinsics camera{262.5, 262.5, 159.5, 119.5, 320, 240};
  // The camera at the robot base, looking level at the hanging garment (§IV: "the camera that is located
  // at the robot base"); its image y is the world's down, so the gripper axis is the camera's y axis. At
  // 2.4 m its 49° vertical field spans the gripper to the floor: hw_emul's trousers held by a leg hem
  // hang 1.6 m (its XPBD cloth stretches about a third under its own weight over such a length).
  Eigen::Vector3f camera_eye{0.0f, -2.4f, 0.95f};
  Eigen::Vector3f camera_target{0.0f, 0.0f, 0.95f};
  Eigen::Vector3f gripper{0.0f, 0.0f, 1.9f};  // world frame, z up
  float vertex_spacing_m = 0.03f;             // cloth mesh resolution (settle cost grows with the vertex count)
  float crumple_m = 0.03f;                    // amplitude of the start's bumps (hw_emul::hang)
  bool sensor_noise = true;                   // hw_emul's Kinect model (axial noise, quantization, shadows)
  std::uint64_t seed = 1;                     // garment proportions, size, material, bumps, turn and sensor noise
  int threads = 0;                            // settles run in parallel; 0: every core. The data do not depend on it
};

// Which hw_emul landmark holds the garment and which one is the desired grasp point, per class.
struct HwEmulArfClass {
  std::string name;                          // as arf_class_names()
  std::string garment_type;                  // hw_emul::GarmentType name
  std::vector<std::string> held_landmarks;   // the lowest point and its symmetric ones (Fig. 3c)
  std::vector<std::string> grasp_landmarks;  // the desired grasp point for each held landmark
};
const std::vector<HwEmulArfClass>& hw_emul_arf_classes();

// Deterministic for a seed at any thread count. Throws weft::Error(invalid_argument) for bad options.
ArfDataset hw_emul_hanging_garments(const HwEmulArfOptions& options);

}  // namespace weft::harness
