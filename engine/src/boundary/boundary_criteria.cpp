// Convexity and contour-length criteria of seed 004 §IV-C (Fig. 5).
#include "weft/engine/boundary/boundary_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weft::contour {
namespace {

constexpr float farthest = std::numeric_limits<float>::infinity();

// A reading, or +inf for none (and for outside the image): a missing reading is the background.
float reading(ConstImageView<float> depth, int x, int y) {
  if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) return farthest;
  const float z = depth.at(x, y);
  return z > 0.0f ? z : farthest;  // NaN fails the test too
}

// depth(p_i*): the nearest reading in the box around p.
float nearest_around(ConstImageView<float> depth, Pixel p, int radius) {
  float best = farthest;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) best = std::min(best, reading(depth, p.x + dx, p.y + dy));
  return best;
}

}  // namespace

std::vector<bool> convex_points(ConstImageView<float> depth, const std::vector<Pixel>& line,
                                const ConvexityParams& params) {
  const int n = static_cast<int>(line.size());
  std::vector<bool> convex(line.size(), false);
  for (int i = 0; i < n; ++i) {
    const Pixel a = line[static_cast<std::size_t>(std::max(0, i - params.tangent_px))];
    const Pixel b = line[static_cast<std::size_t>(std::min(n - 1, i + params.tangent_px))];
    const double tx = b.x - a.x, ty = b.y - a.y, length = std::hypot(tx, ty);
    if (length == 0) continue;
    // The contour's normal, scaled to side_px.
    const double nx = -ty / length * params.side_px, ny = tx / length * params.side_px;
    const Pixel p = line[static_cast<std::size_t>(i)];
    const float centre = nearest_around(depth, p, params.search_radius_px);
    const float left = reading(depth, p.x + static_cast<int>(std::lround(nx)), p.y + static_cast<int>(std::lround(ny)));
    const float right =
        reading(depth, p.x - static_cast<int>(std::lround(nx)), p.y - static_cast<int>(std::lround(ny)));
    convex[static_cast<std::size_t>(i)] = centre < left && centre < right;
  }
  return convex;
}

std::vector<EdgeScore> score_edges(ConstImageView<float> depth, const ContourGraph& graph,
                                   const EdgeCriteria& criteria) {
  std::vector<EdgeScore> scores;
  scores.reserve(graph.edges.size());
  for (const ContourEdge& e : graph.edges) {
    std::vector<Pixel> line{graph.nodes[static_cast<std::size_t>(e.from)]};
    line.insert(line.end(), e.path.begin(), e.path.end());
    line.push_back(graph.nodes[static_cast<std::size_t>(e.to)]);
    const std::vector<bool> convex = convex_points(depth, line, criteria.convexity);
    EdgeScore s;
    s.points = static_cast<int>(e.path.size());
    s.convex_points = static_cast<int>(std::count(convex.begin() + 1, convex.end() - 1, true));
    const bool convex_edge = s.points > 0 && s.convex_points > criteria.min_convex_ratio * s.points;
    s.kept = convex_edge || s.points < criteria.short_edge_px;
    scores.push_back(s);
  }
  return scores;
}

}  // namespace weft::contour
