// The regrasp objective of seed 003 §III (eqs. 1–5) over a garment's anchor points S_g: Gaussians on the UV
// map around the target grasping points, weighted by the recognised grasp-point probabilities, and the
// convergence test f > ξ of §IV-C.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/core/mesh.hpp"

namespace weft::engine {

// S_g: the anchor points (about 15 per garment in the paper) as vertices of the reference mesh and their UVs.
struct AnchorPoints {
  std::vector<int> vertex;          // index into the reference mesh's vertices
  std::vector<Eigen::Vector2d> uv;  // that vertex's UV, the space the Gaussians of eq. (2) live in
};

// The anchors at `vertices` of `reference`; throws weft::Error for a mesh without UVs, an index out of range,
// a repeated vertex or no anchors at all.
AnchorPoints anchors_at(const TriangleMesh& reference, const std::vector<int>& vertices);

// The desired configuration (x_L*, x_R*) and the isotropic covariances σ²I of eq. (5), in UV units.
struct RegraspGoal {
  Eigen::Vector2d left_uv = Eigen::Vector2d::Zero();   // x_L*
  Eigen::Vector2d right_uv = Eigen::Vector2d::Zero();  // x_R*
  double sigma_left = 0.1;                             // standard deviation of the left hand's Gaussian
  double sigma_right = 0.1;
};

// p(x_l, x_r | y) of eq. (3): entry (l, r) is the recognised probability that the left hand holds anchor l
// and the right hand anchor r. Square over S_g, non-negative, summing to 1.
using GraspProbabilities = Eigen::MatrixXd;

// ln N(x | mean, σ²I) for a 2-D isotropic Gaussian: eq. (2)'s factor, in log form so it cannot underflow.
double log_gaussian_uv(const Eigen::Vector2d& x, const Eigen::Vector2d& mean, double sigma);

// Eq. (2) at every pair of anchors, in logs: the "2D score table" of §III-B; (l, r) as in GraspProbabilities.
Eigen::MatrixXd log_score_table(const AnchorPoints& anchors, const RegraspGoal& goal);

// ln f(x_L, x_R | y) of eq. (3), by log-sum-exp over the pairs with p > 0. −∞ when no pair has probability.
double log_regrasp_objective(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p);

// f of eq. (3) itself (may underflow to 0 where log_regrasp_objective does not).
double regrasp_objective(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p);

// f at the desired configuration held for certain: 1 / (2πσ_L² · 2πσ_R²), the largest f can be; a natural
// scale for ξ.
double peak_regrasp_objective(const RegraspGoal& goal);

// §IV-C: the grasping points are on the desired positions when f > ξ (compared in logs). Throws weft::Error
// for ξ that is not positive and finite.
bool regrasp_converged(double log_objective, double xi);

// Throws weft::Error naming what is wrong with the goal (σ not positive and finite, a NaN target) or with p
// (shape other than |S_g|², a negative or NaN entry, a sum other than 1 within 1e-6).
void validate(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p);

}  // namespace weft::engine
