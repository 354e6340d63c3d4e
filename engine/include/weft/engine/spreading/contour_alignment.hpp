// The similarity transform T_s of seed 002 §V: estimated from the IDSC correspondences between the template
// contour C_t and the garment contour C_g, and applied to the template (C_s = T_s{C_t}).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "weft/engine/spreading/table_contour.hpp"

namespace weft::engine {

struct SimilarityParams {
  // The deformations are what the template does not explain: after a first fit to every pair, the fit is
  // repeated on the pairs nearest to it (the paper does not say how T_s is estimated; a least-squares fit
  // to every pair would be pulled towards a folded part).
  double kept_fraction = 0.7;
  int refits = 3;
  // The template is another garment of the type, whose proportions differ (hw_emul's by up to 17 %, real
  // ones more): T_s may also stretch it along its own principal axes, by at most this ratio of one axis's
  // scale to the other's (weft's extension; 1 is the paper's similarity). Bounded, so that a garment folded
  // in half is not explained away as a shorter one.
  double max_proportion_change = 1.25;
};

// The least-squares rotation, scale and translation taking templ[partner[i]] to garment[i] (Umeyama's, then
// the scale split along the template's principal axes within max_proportion_change, alternating with the
// rotation), refitted `refits` times on the kept_fraction of pairs with the smallest residuals. Throws
// weft::Error for a partner list of another length than the garment, a partner out of range, or parameters
// out of range.
Eigen::Affine2d similarity_from_matches(const Contour2& garment, const Contour2& templ, const std::vector<int>& partner,
                                        const SimilarityParams& params = {});

}  // namespace weft::engine
