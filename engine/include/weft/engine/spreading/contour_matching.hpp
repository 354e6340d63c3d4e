// Matching two closed contours point by point (seed 002 §V: "the contours are matched using the IDSC
// matching algorithm"): Ling & Jacobs's dynamic programming over the contour points, which keeps the
// points' order, tried from every starting point of the template.
#pragma once

#include <vector>

#include "weft/engine/spreading/idsc.hpp"

namespace weft::engine {

struct ContourMatchParams {
  double warp_cost = 0.3;  // χ² charged for each step that advances one contour but not the other
};

struct ContourMatch {
  std::vector<int> partner;  // per garment point: the template point matched to it
  int shift = 0;             // the template point matched to garment point 0
  double cost = 0;           // the optimal path's total χ² and warp cost
};

// For each cyclic shift s of the template, the monotone path from (0, s) to (N_g − 1, s − 1) through the
// χ² cost matrix, each step advancing the garment, the template or both (a step that advances only one
// pays warp_cost); the cheapest path over all shifts. Each garment point's partner is the middle template
// point of those the path pairs it with. Counter-clockwise contours both. O(N_g · N_t²). Throws
// weft::Error for descriptors of different bin counts or with fewer than 3 points, or a negative cost.
ContourMatch match_contours(const IdscDescriptors& garment, const IdscDescriptors& templ,
                            const ContourMatchParams& params = {});

}  // namespace weft::engine
