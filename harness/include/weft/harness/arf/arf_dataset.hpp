// Hanging-garment data for Active Random Forests (seed 002 §IV, §VII-B): garments held by one of their
// possible lowest points, seen from equally spaced rotations of the gripper, with the desired grasp point,
// its visibility and the pose vector in every view's camera frame.
//
// These garments are procedural (hw_emul's simulated cloth is arf_hw_emul_dataset.hpp): each class (a garment type held
// by one of its lowest points, Fig. 3c) is a hanging surface of class-specific length and width profile with a
// class-specific protrusion (a sleeve or leg hanging beside the body) and a class-specific desired grasp point; an
// instance varies size (±8 %), how it turned on the gripper (any angle) and its sag, and the sensor adds noise. Views
// are rendered with a pinhole camera by z-buffering each row's cross-section.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/engine/recognition/arf_training.hpp"

namespace weft::harness {

struct ArfDatasetOptions {
  int instances_per_class = 8;
  int viewpoints = 8;
  int width = 64;
  int height = 64;
  float focal_px = 60.0f;
  float noise_m = 0.002f;
  std::uint64_t seed = 1;
};

struct ArfDataset {
  std::vector<engine::ArfGarmentViews> garments;
  std::vector<engine::ArfSample> samples;  // every garment from every start viewpoint
  int classes = 0;
  int viewpoints = 0;
  Eigen::Vector3f gripper{0, 0, 0};  // the rotation axis passes through it, along the camera's y
};

// The classes' names, "type/lowest point" (Fig. 3c: two for shorts and T-shirts, one for the others).
std::vector<std::string> arf_class_names();

ArfDataset synthetic_hanging_garments(const ArfDatasetOptions& options);

// A point (or direction) in relative viewpoint k's camera frame, expressed in the start view's: the
// gripper rotated the garment by k steps of 2π/|V| about its vertical axis.
Eigen::Vector3f to_start_frame(const ArfDataset& data, const Eigen::Vector3f& value, int relative_viewpoint,
                               bool direction);

}  // namespace weft::harness
