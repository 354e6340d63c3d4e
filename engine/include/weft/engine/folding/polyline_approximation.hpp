// The garment contour simplified to a polygon of at most a few dozen points (seed 002 §VI-A): dynamic
// programming for the approximation of an open curve by a polyline (the paper's ref. [45], Perez & Vidal),
// run on the closed contour cut open at several randomly chosen points; the best cut wins.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace weft::folding {

struct PolylineParams {
  int points = 20;         // N of §VI-B: "N ≤ 20 points are always enough"
  int starts = 6;          // random cuts of the closed contour
  int max_samples = 360;   // the contour is subsampled evenly to at most this many points first
  std::uint64_t seed = 1;  // which cuts: same seed → same polygon, to the bit
};

// Indices into `contour` (a closed curve, consecutive points adjacent) of `points` vertices in contour order
// that minimize the sum of squared distances of the skipped points to their polygon side, over the open
// curves starting at each random cut (the DP is exact for a given cut; the cut itself is sampled, so the
// result is not the optimum over all cuts, as in the paper). Throws weft::Error for fewer than 3 points
// asked, a contour with fewer points than asked, or bad parameters.
std::vector<int> approximate_polygon(const std::vector<Eigen::Vector2d>& contour, const PolylineParams& params = {});

// The squared-distance error of a polygon with vertices `indices` (into `contour`, in order) against the
// closed contour: each skipped point against the side that replaces it.
double approximation_error(const std::vector<Eigen::Vector2d>& contour, const std::vector<int>& indices);

}  // namespace weft::folding
