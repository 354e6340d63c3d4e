// The regrasp objective (seed 003 eqs. 2–5) and its convergence test (§IV-C).
#include "weft/engine/regrasp/regrasp_objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

AnchorPoints anchors_at(const TriangleMesh& reference, const std::vector<int>& vertices) {
  require(!vertices.empty(), ErrorCode::invalid_argument, "anchor points: none given");
  require(reference.uv.size() == reference.vertices.size(), ErrorCode::invalid_argument,
          "anchor points: the reference mesh has no UV per vertex");
  AnchorPoints anchors;
  std::set<int> seen;
  for (int v : vertices) {
    require(v >= 0 && v < static_cast<int>(reference.vertices.size()), ErrorCode::invalid_argument,
            "anchor points: vertex " + std::to_string(v) + " is not in the reference mesh");
    require(seen.insert(v).second, ErrorCode::invalid_argument,
            "anchor points: vertex " + std::to_string(v) + " is given twice");
    anchors.vertex.push_back(v);
    anchors.uv.push_back(reference.uv[v].cast<double>());
  }
  return anchors;
}

// Eq. (4)–(5) keep the Gaussian's exponent −‖x − x*‖²/(2σ²) (the paper folds 1/(2σ²) into its σ); the
// normalisation −ln(2πσ²) is kept here so that f stays eq. (3)'s density and ξ means the same for any σ.
double log_gaussian_uv(const Eigen::Vector2d& x, const Eigen::Vector2d& mean, double sigma) {
  return -(x - mean).squaredNorm() / (2 * sigma * sigma) - std::log(2 * std::numbers::pi * sigma * sigma);
}

Eigen::MatrixXd log_score_table(const AnchorPoints& anchors, const RegraspGoal& goal) {
  const auto n = static_cast<Eigen::Index>(anchors.uv.size());
  Eigen::MatrixXd table(n, n);
  for (Eigen::Index l = 0; l < n; ++l)
    for (Eigen::Index r = 0; r < n; ++r)
      table(l, r) = log_gaussian_uv(anchors.uv[l], goal.left_uv, goal.sigma_left) +
                    log_gaussian_uv(anchors.uv[r], goal.right_uv, goal.sigma_right);
  return table;
}

// Eq. (3) is a sum over pairs, so its logarithm is a log-sum-exp: the paper's eqs. (4)–(5) print the sum
// outside the logarithm, which would be the log of a product over pairs and not eq. (3); the exact
// logarithm is what "optimise ln f to avoid numerical problems" needs.
double log_regrasp_objective(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p) {
  validate(anchors, goal, p);
  const Eigen::MatrixXd terms = log_score_table(anchors, goal).array() + p.array().log();
  const double top = terms.maxCoeff();
  if (!std::isfinite(top)) return -std::numeric_limits<double>::infinity();
  return top + std::log((terms.array() - top).exp().sum());
}

double regrasp_objective(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p) {
  return std::exp(log_regrasp_objective(anchors, goal, p));
}

double peak_regrasp_objective(const RegraspGoal& goal) {
  const double two_pi = 2 * std::numbers::pi;
  return 1 / (two_pi * goal.sigma_left * goal.sigma_left * two_pi * goal.sigma_right * goal.sigma_right);
}

bool regrasp_converged(double log_objective, double xi) {
  require(positive_finite(xi), ErrorCode::invalid_argument, "regrasp convergence: ξ must be positive and finite");
  return log_objective > std::log(xi);
}

void validate(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p) {
  require(!anchors.uv.empty() && anchors.uv.size() == anchors.vertex.size(), ErrorCode::invalid_argument,
          "regrasp objective: the anchor set is empty or its vertices and UVs differ in count");
  require(positive_finite(goal.sigma_left) && positive_finite(goal.sigma_right), ErrorCode::invalid_argument,
          "regrasp objective: σ_L and σ_R must be positive and finite");
  require(goal.left_uv.allFinite() && goal.right_uv.allFinite(), ErrorCode::invalid_argument,
          "regrasp objective: the target grasping points x_L*, x_R* must be finite");
  const auto n = static_cast<Eigen::Index>(anchors.uv.size());
  require(p.rows() == n && p.cols() == n, ErrorCode::size_mismatch,
          "regrasp objective: grasp probabilities are " + std::to_string(p.rows()) + "x" + std::to_string(p.cols()) +
              ", the anchor set needs " + std::to_string(n) + "x" + std::to_string(n));
  require(p.allFinite() && p.minCoeff() >= 0, ErrorCode::invalid_argument,
          "regrasp objective: grasp probabilities must be finite and non-negative");
  require(std::abs(p.sum() - 1) <= 1e-6, ErrorCode::invalid_argument,
          "regrasp objective: grasp probabilities sum to " + std::to_string(p.sum()) + ", not 1");
}

}  // namespace weft::engine
