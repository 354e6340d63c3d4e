// Trimmed Umeyama fit of the template to the garment contour (contour_alignment.hpp).
#include "weft/engine/spreading/contour_alignment.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

Eigen::Affine2d fit(const Contour2& garment, const Contour2& templ, const std::vector<int>& partner,
                    const std::vector<std::size_t>& pairs) {
  Eigen::MatrixXd from(2, static_cast<Eigen::Index>(pairs.size())), to(2, static_cast<Eigen::Index>(pairs.size()));
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    from.col(static_cast<Eigen::Index>(k)) = templ[static_cast<std::size_t>(partner[pairs[k]])];
    to.col(static_cast<Eigen::Index>(k)) = garment[pairs[k]];
  }
  const Eigen::Matrix3d m = Eigen::umeyama(from, to, true);
  return Eigen::Affine2d(m);
}

}  // namespace

Eigen::Affine2d similarity_from_matches(const Contour2& garment, const Contour2& templ, const std::vector<int>& partner,
                                        const SimilarityParams& params) {
  require(partner.size() == garment.size() && garment.size() >= 3, ErrorCode::invalid_argument,
          "similarity: needs one template partner per garment point, at least 3");
  require(params.kept_fraction > 0 && params.kept_fraction <= 1 && params.refits >= 0, ErrorCode::invalid_argument,
          "similarity: kept_fraction must be in (0, 1] and refits ≥ 0");
  for (int p : partner) {
    require(p >= 0 && static_cast<std::size_t>(p) < templ.size(), ErrorCode::invalid_argument,
            "similarity: a partner index is outside the template");
  }
  std::vector<std::size_t> pairs(garment.size());
  std::iota(pairs.begin(), pairs.end(), std::size_t{0});
  Eigen::Affine2d transform = fit(garment, templ, partner, pairs);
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
    transform = fit(garment, templ, partner, pairs);
  }
  return transform;
}

}  // namespace weft::engine
