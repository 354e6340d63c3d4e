// The edge criteria that shrink the contour graph before its simple cycles are searched (seed 004, §IV-C):
// the convexity criterion (a garment's boundary sticks out towards the sensor, Fig. 5) and the contour-length
// criterion (very short edges must not break a cycle). An edge stays in the graph if it matches at least one.
#pragma once

#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/boundary/contour_graph.hpp"

namespace weft::contour {

struct ConvexityParams {
  int search_radius_px = 2;  // p_i*: the nearest pixel within this box radius of p_i (skeletons drift)
  int side_px = 5;           // p_i^l, p_i^r: this far from p_i along the contour's normal, either side
  int tangent_px = 3;        // the tangent at p_i is the chord from the point this many steps back to as many ahead
};

struct EdgeCriteria {
  ConvexityParams convexity;
  double min_convex_ratio = 0.7;  // an edge matches the convexity criterion when more of its points do
  int short_edge_px = 4;          // an edge matches the contour-length criterion when shorter than this
};

struct EdgeScore {
  int points = 0;         // pixels of the edge's path
  int convex_points = 0;  // of those, how many fulfil the convexity criterion
  bool kept = false;      // matches at least one criterion
};

// Whether each pixel of `line` (an 8-connected chain, in order) fulfils the convexity criterion against
// `depth` (metres; NaN, 0 or negative = no reading, which counts as farther than anything, and so does a
// side pixel outside the image): depth(p_i*) < depth(p_i^l) and depth(p_i*) < depth(p_i^r).
std::vector<bool> convex_points(ConstImageView<float> depth, const std::vector<Pixel>& line,
                                const ConvexityParams& params);

// Scores every edge of `graph`; each path is extended by its end nodes for the tangents.
std::vector<EdgeScore> score_edges(ConstImageView<float> depth, const ContourGraph& graph,
                                   const EdgeCriteria& criteria);

}  // namespace weft::contour
