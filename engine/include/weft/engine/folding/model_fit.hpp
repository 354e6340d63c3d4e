// Matching a polygonal model to a simplified garment contour (seed 002 §VI-B): the mapping g of the N
// contour points to the M model vertices (or to an edge) that keeps their order and minimizes the cost
// C(g) of eq. (14), the sum of vertex (eq. 11), edge (eq. 12) and segment (eq. 13) costs, found by the
// dynamic programming of Algorithm 3 for every shift of the points and every point mapped to w_M: O(N⁵M).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "weft/engine/folding/polygon_model.hpp"

namespace weft::folding {

struct ModelFitWeights {
  double vertex = 1.0;      // λ_W
  double edge = 1.0 / 3.0;  // λ_E
  double segment = 1.0;     // λ_S
};

struct ModelFit {
  double cost = 0;                        // C(g) of the optimal mapping
  std::vector<int> point_of_vertex;       // g⁻¹(w_m): an index into the contour points, per model vertex
  std::vector<Eigen::Vector2d> vertices;  // those points: the garment's landmarks
};

// `points` is the simplified contour p_1 … p_N, counter-clockwise (the model's orientation). Throws
// weft::Error when N ≤ M, for a clockwise or non-finite contour, or a model with fewer than 3 vertices.
ModelFit fit_model(const std::vector<Eigen::Vector2d>& points, const PolygonModel& model,
                   const ModelFitWeights& weights = {});

}  // namespace weft::folding
