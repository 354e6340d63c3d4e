// A trained Active Random Forest (seed 002 §IV-B): the flat forest the traversal hot path walks, and what
// each leaf stores — P(c) and the first two modes of the grasp point g and the pose vector p per class —
// with a versioned binary file format.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "weft/core/arf_forest.hpp"

namespace weft::engine {

// One mode of a leaf's g or p for one class: where, and its weight (the share of the leaf's samples of
// that class in the mode, times P(c), as the paper's leaves weight modes "by the class probability").
struct ArfMode {
  Eigen::Vector3f value = Eigen::Vector3f::Zero();
  float weight = 0;  // 0: no mode
};

inline constexpr int arf_modes_per_class = 2;

struct ArfModel {
  int classes = 0;
  arf::Forest forest;
  // Per node (leaves meaningful, split nodes zero): nodes × classes probabilities, and nodes × classes ×
  // arf_modes_per_class modes in the start view: g as its place in the garment box and its depth behind
  // the seen surface (grasp_in_view.hpp), p a unit vector in the camera frame.
  std::vector<float> class_probability;
  std::vector<ArfMode> grasp_modes;
  std::vector<ArfMode> pose_modes;

  float probability(std::int32_t node, int c) const { return class_probability[node * classes + c]; }
  const ArfMode& grasp_mode(std::int32_t node, int c, int m) const {
    return grasp_modes[(node * classes + c) * arf_modes_per_class + m];
  }
  const ArfMode& pose_mode(std::int32_t node, int c, int m) const {
    return pose_modes[(node * classes + c) * arf_modes_per_class + m];
  }
};

// Throws weft::Error(invalid_argument) when the forest is invalid (arf::validate) or the leaf tables do not
// match it.
void validate(const ArfModel& model);

// File format "WEFTARF", version arf_file_version: a header (magic, version, classes, viewpoints, trees,
// nodes), the tables in little-endian order, and an FNV-1a 64-bit checksum of everything before it. load
// throws weft::Error(bad_file) for a missing, truncated, tampered (checksum), wrong-version or
// inconsistent file, naming which.
// Version 2: grasp modes in grasp_in_view's coordinates (version 1 held camera-frame metres).
inline constexpr std::uint32_t arf_file_version = 2;
void save(const ArfModel& model, const std::string& path);
ArfModel load_arf_model(const std::string& path);

}  // namespace weft::engine
