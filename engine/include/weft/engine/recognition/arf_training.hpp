// Active Random Forest training (seed 002 §IV-B): random pixel tests scored by Q_class (eq. 3) until a
// node's classes are pure enough (max P(c) > t_c, eq. 2), then by Q_reg (eq. 4) on the grasp point or the
// pose; training and validation halves whose Jeffrey divergence decides action-selection nodes (t_Δ),
// where the test's viewpoint is drawn from P(v) = W(v)·B(v) (eqs. 5–7); leaves with P(c) and two modes of
// g and p per class. g is regressed as its place in the start view's garment box and its depth behind the surface seen
// there (grasp_in_view.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "weft/core/arf_forest.hpp"
#include "weft/core/camera.hpp"
#include "weft/core/image.hpp"
#include "weft/engine/recognition/arf_model.hpp"

namespace weft::engine {

// One hanging configuration (a garment held by one of its lowest points) seen from every viewpoint; the
// viewpoints are equally spaced rotations of the gripper, in the order it rotates.
struct ArfGarmentViews {
  std::vector<Image<float>> views;     // per viewpoint: depth m and mean curvature (arf_view_channels)
  std::vector<arf::GarmentBox> boxes;  // the garment's box in each view
  int garment_class = 0;
  std::vector<Eigen::Vector3f> grasp;       // g(v): the desired grasp point in viewpoint v's camera frame
  std::vector<Eigen::Vector3f> pose;        // p(v): the unit pose vector in viewpoint v's camera frame
  std::vector<std::uint8_t> grasp_visible;  // b(s, v) of eq. (7)
  CameraIntrinsics camera;                  // the views' camera: the trees regress g by its place in the box
};

// A sample: a configuration and the viewpoint inference starts from. Its relative viewpoint k is
// configuration viewpoint (start + k) mod |V|; its targets are g and p of the start view.
struct ArfSample {
  int garment = 0;
  int start = 0;
};

struct ArfTrainingParameters {
  int trees = 100;
  int max_depth = 20;
  int min_samples = 4;          // a node with fewer than 2·min_samples becomes a leaf
  int tests_per_node = 100;     // random tests (test, channel, viewpoint, offsets) scored in a node
  int thresholds_per_test = 6;  // thresholds per test, each a random sample's response
  float class_purity = 0.9f;    // t_c of eq. (2)
  // t_Δ: a node whose training and validation posteriors diverge more becomes an action-selection node.
  // Infinity trains a plain Random Forest on the first view (no action-selection nodes). 0.3 gives about the
  // paper's 5 views a garment on weft's procedural garments (bench_results/arf_table1.md).
  double divergence_threshold = 0.3;
  double rho = 1.0;                 // ρ of eq. (5)
  bool uniform_viewpoints = false;  // P(v) uniform over V (Table I's equal-cost setting)
  float offset_reach = 0.15f;       // offsets are box fractions in [−reach, 1 + reach]
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every core; the forest does not depend on it
};

// Trains a forest of `classes` classes on `samples` of `garments` (all with the same viewpoint count).
// Deterministic for a seed: tree t draws from its own generator. `tree_done(count)` is called, serialized,
// as trees finish (for a progress line). Throws weft::Error(invalid_argument) for inconsistent data.
ArfModel train_arf(std::span<const ArfGarmentViews> garments, std::span<const ArfSample> samples, int classes,
                   const ArfTrainingParameters& parameters, const std::function<void(int)>& tree_done = {});

// Jeffrey divergence of two class histograms (Laplace-smoothed counts), Σ (p − q) ln(p / q).
double jeffrey_divergence(std::span<const double> p_counts, std::span<const double> q_counts);

}  // namespace weft::engine
