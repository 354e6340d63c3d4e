// Trimmed, proportion-tolerant Umeyama fit of the template to the garment contour (contour_alignment.hpp).
#include "weft/engine/spreading/contour_alignment.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

constexpr int proportion_rounds = 4;  // scale-then-rotation rounds of the stretched fit; it settles within these

// The template's principal axes (columns), from the covariance of its points.
Eigen::Matrix2d principal_axes(const Contour2& templ) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : templ) mean += p / static_cast<double>(templ.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& p : templ) covariance += (p - mean) * (p - mean).transpose();
  Eigen::Matrix2d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvectors();
  if (axes.determinant() < 0) axes.col(1) = -axes.col(1);  // a rotation, so that the fit's rotation stays one
  return axes;
}

// Rotation R and scales S along the template's axes Q (diagonal) minimising Σ|R S Qᵀ t + τ − g|², the
// ratio of the two scales bounded; starting from Umeyama's similarity.
Eigen::Affine2d fit(const Contour2& garment, const Contour2& templ, const std::vector<int>& partner,
                    const std::vector<std::size_t>& pairs, const Eigen::Matrix2d& axes, double max_ratio) {
  const auto n = static_cast<Eigen::Index>(pairs.size());
  Eigen::MatrixXd from(2, n), to(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    from.col(k) = axes.transpose() * templ[static_cast<std::size_t>(partner[pairs[static_cast<std::size_t>(k)]])];
    to.col(k) = garment[pairs[static_cast<std::size_t>(k)]];
  }
  const Eigen::Vector2d from_mean = from.rowwise().mean(), to_mean = to.rowwise().mean();
  const Eigen::MatrixXd u = from.colwise() - from_mean, w = to.colwise() - to_mean;
  const Eigen::Matrix3d similarity = Eigen::umeyama(from, to, true);
  const double uniform = similarity.topLeftCorner<2, 2>().determinant() > 0
                             ? std::sqrt(similarity.topLeftCorner<2, 2>().determinant())
                             : 1.0;
  Eigen::Matrix2d rotation = similarity.topLeftCorner<2, 2>() / uniform;
  Eigen::Vector2d scale = Eigen::Vector2d::Constant(uniform);
  for (int round = 0; round < proportion_rounds && max_ratio > 1; ++round) {
    const Eigen::MatrixXd back = rotation.transpose() * w;  // the garment in the template's axes
    for (int a = 0; a < 2; ++a) {
      const double norm = u.row(a).squaredNorm();
      if (norm > 0) scale(a) = std::max(1e-9, u.row(a).dot(back.row(a)) / norm);
    }
    const double mean = std::sqrt(scale(0) * scale(1));
    const double ratio = std::clamp(scale(0) / scale(1), 1 / max_ratio, max_ratio);
    scale = Eigen::Vector2d(mean * std::sqrt(ratio), mean / std::sqrt(ratio));
    const Eigen::Matrix3d turn = Eigen::umeyama(scale.asDiagonal() * u, w, false);
    rotation = turn.topLeftCorner<2, 2>();
  }
  Eigen::Affine2d transform = Eigen::Affine2d::Identity();
  transform.linear() = rotation * scale.asDiagonal() * axes.transpose();
  transform.translation() = to_mean - rotation * scale.asDiagonal() * from_mean;
  return transform;
}

}  // namespace

Eigen::Affine2d similarity_from_matches(const Contour2& garment, const Contour2& templ, const std::vector<int>& partner,
                                        const SimilarityParams& params) {
  require(partner.size() == garment.size() && garment.size() >= 3, ErrorCode::invalid_argument,
          "similarity: needs one template partner per garment point, at least 3");
  require(
      params.kept_fraction > 0 && params.kept_fraction <= 1 && params.refits >= 0 && params.max_proportion_change >= 1,
      ErrorCode::invalid_argument,
      "similarity: kept_fraction must be in (0, 1], refits ≥ 0 and max_proportion_change ≥ 1");
  for (int p : partner) {
    require(p >= 0 && static_cast<std::size_t>(p) < templ.size(), ErrorCode::invalid_argument,
            "similarity: a partner index is outside the template");
  }
  std::vector<std::size_t> pairs(garment.size());
  std::iota(pairs.begin(), pairs.end(), std::size_t{0});
  const Eigen::Matrix2d axes = principal_axes(templ);
  Eigen::Affine2d transform = fit(garment, templ, partner, pairs, axes, params.max_proportion_change);
  const std::size_t kept = std::max<std::size_t>(3, static_cast<std::size_t>(params.kept_fraction * garment.size()));
  for (int r = 0; r < params.refits; ++r) {
    std::vector<double> residual(garment.size());
    for (std::size_t i = 0; i < garment.size(); ++i) {
      residual[i] = (transform * templ[static_cast<std::size_t>(partner[i])] - garment[i]).norm();
    }
    std::iota(pairs.begin(), pairs.end(), std::size_t{0});
    std::stable_sort(pairs.begin(), pairs.end(),
                     [&](std::size_t a, std::size_t b) { return residual[a] < residual[b]; });
    pairs.resize(kept);
    std::sort(pairs.begin(), pairs.end());
    transform = fit(garment, templ, partner, pairs, axes, params.max_proportion_change);
  }
  return transform;
}

}  // namespace weft::engine
