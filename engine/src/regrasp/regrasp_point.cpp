// Choosing the next regrasp (seed 003 eqs. 1 and 3) and mapping it to the reconstruction (§IV-B).
#include "weft/engine/regrasp/regrasp_point.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// ln Σ_i exp(log_weight_i + ln marginal_i): the held hand's expected Gaussian factor of eq. (3).
double log_expected_factor(const Eigen::VectorXd& marginal, const std::vector<Eigen::Vector2d>& uv,
                           const Eigen::Vector2d& mean, double sigma) {
  double top = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd terms(marginal.size());
  for (Eigen::Index i = 0; i < marginal.size(); ++i) {
    terms[i] = log_gaussian_uv(uv[i], mean, sigma) + std::log(marginal[i]);
    top = std::max(top, terms[i]);
  }
  if (!std::isfinite(top)) return top;
  return top + std::log((terms.array() - top).exp().sum());
}

struct HandOption {
  int anchor = -1;
  double log_objective = -std::numeric_limits<double>::infinity();
};

// The best anchor for the regrasping hand whose target is (mean, sigma), with the held hand's marginal.
HandOption best_for_hand(const AnchorPoints& anchors, const Eigen::VectorXd& held_marginal,
                         const Eigen::Vector2d& held_mean, double held_sigma, const Eigen::Vector2d& mean,
                         double sigma) {
  Eigen::Index held_anchor = 0;
  held_marginal.maxCoeff(&held_anchor);
  const double held = log_expected_factor(held_marginal, anchors.uv, held_mean, held_sigma);
  HandOption best;
  for (int a = 0; a < static_cast<int>(anchors.uv.size()); ++a) {
    if (a == held_anchor) continue;
    const double value = held + log_gaussian_uv(anchors.uv[a], mean, sigma);
    if (value > best.log_objective) best = {a, value};
  }
  return best;
}

}  // namespace

RegraspChoice choose_regrasp(const AnchorPoints& anchors, const RegraspGoal& goal, const GraspProbabilities& p) {
  validate(anchors, goal, p);
  require(anchors.uv.size() >= 2, ErrorCode::invalid_argument, "regrasp choice: needs at least two anchor points");
  const Eigen::VectorXd left_marginal = p.rowwise().sum(), right_marginal = p.colwise().sum().transpose();
  const HandOption right =
      best_for_hand(anchors, left_marginal, goal.left_uv, goal.sigma_left, goal.right_uv, goal.sigma_right);
  const HandOption left =
      best_for_hand(anchors, right_marginal, goal.right_uv, goal.sigma_right, goal.left_uv, goal.sigma_left);
  const bool use_left = left.log_objective > right.log_objective;
  const HandOption& chosen = use_left ? left : right;
  return {use_left ? Hand::left : Hand::right, chosen.anchor, anchors.vertex[chosen.anchor], chosen.log_objective};
}

ReconstructionPoint map_to_reconstruction(const TriangleMesh& registered, int reference_vertex,
                                          const TriangleMesh& reconstruction) {
  require(reference_vertex >= 0 && reference_vertex < static_cast<int>(registered.vertices.size()),
          ErrorCode::invalid_argument,
          "regrasp mapping: vertex " + std::to_string(reference_vertex) + " is not in the registered mesh");
  const Eigen::Vector3f anchor = registered.vertices[reference_vertex];
  require(anchor.allFinite(), ErrorCode::invalid_argument, "regrasp mapping: the registered anchor is not finite");
  ReconstructionPoint best;
  float best_squared = std::numeric_limits<float>::infinity();
  for (int i = 0; i < static_cast<int>(reconstruction.vertices.size()); ++i) {
    const float d = (reconstruction.vertices[i] - anchor).squaredNorm();
    if (d < best_squared) best_squared = d, best.vertex = i;  // NaN compares false: skipped
  }
  require(std::isfinite(best_squared), ErrorCode::invalid_argument,
          "regrasp mapping: the reconstruction has no finite vertex");
  best.position = reconstruction.vertices[best.vertex];
  best.distance_m = std::sqrt(best_squared);
  return best;
}

}  // namespace weft::engine
