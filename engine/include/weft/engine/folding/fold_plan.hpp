// The folds of a spread garment (seed 002 §VI-C, Fig. 1i–k and Fig. 11), placed by the landmarks of its
// matched polygonal model: towels and the lower body in half lengthwise then across (2 folds, §VII-B), the
// upper body's left and right sides (with the sleeves) over its middle, then bottom over top (3 folds).
#pragma once

#include <vector>

#include "weft/engine/folding/fold_geometry.hpp"
#include "weft/engine/folding/model_fit.hpp"
#include "weft/engine/folding/polygon_model.hpp"

namespace weft::folding {

// The fold lines in order, in the fitted contour's coordinates. Throws weft::Error for a model that is not
// one of polygon_model()'s or a fit with another vertex count.
std::vector<FoldLine> fold_lines(const PolygonModel& model, const ModelFit& fit);

}  // namespace weft::folding
