// Seeded random forests and depth views for Active Random Forest traversal, shared by `weft check arf`,
// the tests and the benchmarks.
#pragma once

#include <string>
#include <vector>

#include "weft/core/arf_forest.hpp"
#include "weft/core/image.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {

struct RandomForestShape {
  int trees = 10;
  int max_depth = 20;         // no leaf deeper
  double split_chance = 0.8;  // of a node above max_depth becoming a split
  int max_nodes_per_tree = 4000;
  int viewpoints = 1;
  bool dense = false;  // offsets in pixel·metres (dense mode) rather than box fractions (view mode)
};

// One random split node of `shape` (its left child unset): a test, channel, viewpoint, offsets, threshold.
arf::Node random_split(CaseRandom& random, const RandomForestShape& shape);

// A random valid forest of `shape`: random tests, channels, viewpoints, offsets (some reaching far outside
// the image) and thresholds (some extreme), grown breadth-first.
arf::Forest random_forest(CaseRandom& random, const RandomForestShape& shape);

// A synthetic two-plane view (depth m, curvature) of a hanging garment-like blob on a NaN or far
// background, with NaN holes, and sometimes extreme depths (tiny, huge, negative, infinite); `garment`
// receives the blob's bounding box (inside the image).
Image<float> random_view(CaseRandom& random, int width, int height, arf::GarmentBox& garment);

}  // namespace weft::harness
