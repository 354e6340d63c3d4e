// Inner distances of a closed contour (Ling & Jacobs's inner-distance shape context, the IDSC that seed 002
// §V matches contours with, its ref. [40]): between two contour points, the length of the shortest path
// that stays inside the shape, and the contour point where that path first turns, which gives its
// direction at the start (the inner angle).
#pragma once

#include <vector>

#include "weft/engine/spreading/table_contour.hpp"

namespace weft::engine {

struct InnerDistances {
  int points = 0;
  std::vector<double> distance;  // points × points, row-major, in the contour's units
  std::vector<int> first_step;   // points × points: the path from i to j leaves i straight towards this point
  double at(int i, int j) const { return distance[static_cast<std::size_t>(i) * points + j]; }
  int step(int i, int j) const { return first_step[static_cast<std::size_t>(i) * points + j]; }
};

struct InnerDistanceParams {
  double tolerance_fraction = 1e-3;  // of the mean point spacing: nearer than this to the border is on it
};

// Two contour points are joined when the segment between them lies in the polygon, its border included
// (no edge crosses it and it is not outside; O(N³) tests); the distances are the shortest paths over those
// segments (Floyd–Warshall, ties kept by the lower intermediate index, so the result is one fixed function
// of the contour). Throws weft::Error for fewer than 3 points, non-finite points or bad parameters.
InnerDistances inner_distances(const Contour2& contour, const InnerDistanceParams& params = {});

}  // namespace weft::engine
