// Table I of seed 002 on weft's hanging-garment data: ARF against a plain Random Forest on one view and on
// random views, with §VII-B's criteria (class; grasp point within 10 cm; pose within 18°).
#pragma once

#include <string>
#include <vector>

#include "weft/engine/recognition/arf_training.hpp"
#include "weft/harness/arf/arf_dataset.hpp"
#include "weft/harness/arf/arf_hw_emul_dataset.hpp"

namespace weft::harness {

// Where the hanging garments come from: procedural surfaces (arf_dataset.hpp) or hw_emul's cloth
// (arf_hw_emul_dataset.hpp).
enum class ArfDataSource { synthetic, hw_emul };

struct ArfEvaluationOptions {
  ArfDataSource data = ArfDataSource::synthetic;
  ArfDatasetOptions train{};
  ArfDatasetOptions test{};  // other garments: another seed
  HwEmulArfOptions hw_emul_train{};
  HwEmulArfOptions hw_emul_test{};      // other garment instances: another seed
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
  double mean_view_ms = 0;  // wall time of one view's analysis (traversal and voting)
};

struct ArfEvaluation {
  std::vector<ArfMethodScore> methods;        // Single RF, Random RF, ARF
  std::vector<ArfMethodScore> arf_per_class;  // ARF's scores on each class's test samples (named by class)
  int train_samples = 0;
  int test_samples = 0;
  double data_seconds = 0;  // generating both data sets
  double train_seconds = 0;
  double grasp_visible = 0;  // share of the test samples whose start view shows the desired grasp point
};

inline constexpr float grasp_tolerance_m = 0.10f;
inline constexpr float pose_tolerance_deg = 18.0f;

ArfEvaluation evaluate_arf(const ArfEvaluationOptions& options);
// The same on data made already (of the data options only the test seed is used: it seeds the random
// strategy).
ArfEvaluation evaluate_arf(const ArfDataset& train, const ArfDataset& test, const ArfEvaluationOptions& options);

ArfDataset arf_dataset(const ArfEvaluationOptions& options, bool test);

// One data source's section of bench_results/arf_table1.md: the table beside the paper's Table I, ARF per
// class, and the sizes and seeds that produced it.
std::string arf_table1_markdown(const ArfEvaluation& evaluation, const ArfEvaluationOptions& options);

// The file `existing` (empty: a new one) with `section` in place of the section with the same heading, or
// appended: each data source rewrites its own section and keeps the others.
std::string with_arf_table1_section(const std::string& existing, const std::string& section);

}  // namespace weft::harness
