// Table I of seed 002 on weft's hanging-garment data: ARF against a plain Random Forest on one view and on
// random views, with §VII-B's criteria (class; grasp point within 10 cm; pose within 18°).
#pragma once

#include <string>
#include <vector>

#include "weft/engine/arf_training.hpp"
#include "weft/harness/arf_dataset.hpp"

namespace weft::harness {

struct ArfEvaluationOptions {
  ArfDatasetOptions train{};
  ArfDatasetOptions test{};            // other garments: another seed
  engine::ArfTrainingParameters arf{};  // the plain forest is the same with t_Δ = ∞
  std::string save_model;               // where to save the trained ARF (empty: nowhere)
  bool progress = true;                 // a progress line on a terminal
};

struct ArfMethodScore {
  std::string name;
  double classification = 0;  // fractions of the test samples
  double grasp = 0;
  double pose = 0;
  double mean_views = 0;
  double mean_view_ms = 0;    // wall time of one view's analysis (traversal and voting)
};

struct ArfEvaluation {
  std::vector<ArfMethodScore> methods;  // Single RF, Random RF, ARF
  int train_samples = 0;
  int test_samples = 0;
  double train_seconds = 0;
};

inline constexpr float grasp_tolerance_m = 0.10f;
inline constexpr float pose_tolerance_deg = 18.0f;

ArfEvaluation evaluate_arf(const ArfEvaluationOptions& options);

// The table beside the paper's Table I, with the sizes and seeds that produced it.
std::string arf_table1_markdown(const ArfEvaluation& evaluation, const ArfEvaluationOptions& options);

}  // namespace weft::harness
