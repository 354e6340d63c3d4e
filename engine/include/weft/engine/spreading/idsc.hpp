// The inner-distance shape context of every point of a closed contour (seed 002 §V matches the laid
// garment's contour to its template by IDSC, ref. [40], Ling & Jacobs): a log-polar histogram of where the
// other points lie, counted in inner distance and inner angle instead of Euclidean distance and angle, so
// that it is invariant to translation, rotation, scale and articulation of the parts.
#pragma once

#include <vector>

#include "weft/engine/spreading/inner_distance.hpp"

namespace weft::engine {

struct IdscParams {
  int distance_bins = 5;  // Ling & Jacobs's 5 log-distance × 12 angle bins
  int angle_bins = 12;
  double inner_radius = 0.125;  // the bins span [1/8, 2] × the mean inner distance (Belongie's shape context);
  double outer_radius = 2.0;    // nearer and farther points fall in the first and last distance bin
  InnerDistanceParams inner;
};

struct IdscDescriptors {
  int points = 0, bins = 0;
  std::vector<float> histograms;  // points × bins (distance bin major); each sums to 1
  const float* at(int i) const { return &histograms[static_cast<std::size_t>(i) * bins]; }
};

// Point i's histogram counts every other point j by log(d(i, j) / mean d) and by the inner angle: the
// direction in which the shortest inner path to j leaves i, measured counter-clockwise from the contour's
// tangent at i (p_{i+1} − p_{i−1}), so the descriptor turns with the shape; angle bin 0 is centred on the
// tangent. Points j the shape cannot reach
// (a contour that crosses itself) are not counted. Throws weft::Error as inner_distances does, or for bins
// or radii out of range.
IdscDescriptors idsc(const Contour2& contour, const IdscParams& params = {});

// The χ² test statistic ½ Σ (a − b)² / (a + b) between two histograms of `bins` bins: 0 for equal ones,
// at most 1 for normalized ones.
double chi_square(const float* a, const float* b, int bins);

}  // namespace weft::engine
