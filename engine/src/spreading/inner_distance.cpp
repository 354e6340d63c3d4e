// Inner distances by visibility inside the polygon and all-pairs shortest paths (inner_distance.hpp).
#include "weft/engine/spreading/inner_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "weft/core/error.hpp"

namespace weft::engine {
namespace {

// Exact visibility inside the polygon, with a tolerance `eps` (a small fraction of the point spacing) so
// that a chord along a straight stretch of border, or touching it at a vertex, counts as inside however
// the contour was turned or scaled.
struct Polygon {
  const Contour2& p;
  double eps;

  static double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

  double distance_to_border(const Eigen::Vector2d& q) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Eigen::Vector2d& a = p[k];
      const Eigen::Vector2d ab = p[(k + 1) % p.size()] - a;
      const double t = std::clamp((q - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
      best = std::min(best, (a + t * ab - q).norm());
    }
    return best;
  }
  bool contains(const Eigen::Vector2d& q) const {  // even-odd rule, or on the border
    bool in = false;
    for (std::size_t k = 0, l = p.size() - 1; k < p.size(); l = k++) {
      const Eigen::Vector2d &a = p[k], &b = p[l];
      if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
        in = !in;
    }
    return in || distance_to_border(q) <= eps;
  }
  // Whether segments ab and cd cross at a point inside both (not merely touch or run along each other).
  bool cross_properly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                      const Eigen::Vector2d& d) const {
    const double lab = (b - a).norm(), lcd = (d - c).norm();
    const double c1 = cross(b - a, c - a) / lab, c2 = cross(b - a, d - a) / lab;  // signed distances from line ab
    const double c3 = cross(d - c, a - c) / lcd, c4 = cross(d - c, b - c) / lcd;  // … and from line cd
    return ((c1 > eps && c2 < -eps) || (c1 < -eps && c2 > eps)) && ((c3 > eps && c4 < -eps) || (c3 < -eps && c4 > eps));
  }
  bool sees(std::size_t i, std::size_t j) const {
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t l = (k + 1) % n;
      if (k == i || k == j || l == i || l == j) continue;
      if (std::max(p[i].x(), p[j].x()) < std::min(p[k].x(), p[l].x()) - eps ||
          std::min(p[i].x(), p[j].x()) > std::max(p[k].x(), p[l].x()) + eps ||
          std::max(p[i].y(), p[j].y()) < std::min(p[k].y(), p[l].y()) - eps ||
          std::min(p[i].y(), p[j].y()) > std::max(p[k].y(), p[l].y()) + eps) {
        continue;  // the boxes do not meet
      }
      if (cross_properly(p[i], p[j], p[k], p[l])) return false;
    }
    // No edge crosses it: the chord is wholly inside or wholly outside; its quarter points tell which (a
    // chord may pass through a reflex vertex, where the midpoint alone could lie on the border).
    return contains(0.75 * p[i] + 0.25 * p[j]) && contains(0.5 * (p[i] + p[j])) && contains(0.25 * p[i] + 0.75 * p[j]);
  }
};

}  // namespace

InnerDistances inner_distances(const Contour2& contour, const InnerDistanceParams& params) {
  const int n = static_cast<int>(contour.size());
  require(n >= 3, ErrorCode::invalid_argument, "inner distances: a contour needs at least 3 points");
  require(params.tolerance_fraction >= 0 && params.tolerance_fraction < 0.5, ErrorCode::invalid_argument,
          "inner distances: tolerance_fraction must be in [0, 0.5)");
  double length = 0;
  for (int i = 0; i < n; ++i) {
    require(contour[static_cast<std::size_t>(i)].allFinite(), ErrorCode::invalid_argument,
            "inner distances: contour point " + std::to_string(i) + " is not finite");
    length += (contour[static_cast<std::size_t>((i + 1) % n)] - contour[static_cast<std::size_t>(i)]).norm();
  }
  require(length > 0, ErrorCode::invalid_argument, "inner distances: the contour has no length");
  const Polygon shape{contour, params.tolerance_fraction * length / n};

  InnerDistances d;
  d.points = n;
  const std::size_t nn = static_cast<std::size_t>(n) * n;
  d.distance.assign(nn, std::numeric_limits<double>::infinity());
  d.first_step.assign(nn, -1);
  // Each pair's visibility is its own test: rows in parallel give the same result at any thread count.
#pragma omp parallel for schedule(dynamic, 4)
  for (int i = 0; i < n; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    d.distance[ii * n + ii] = 0;
    d.first_step[ii * n + ii] = i;
    for (int j = i + 1; j < n; ++j) {  // the pair's other cell too: only row i's thread writes either
      const std::size_t jj = static_cast<std::size_t>(j);
      // Neighbours along the contour are always joined: the border is part of the shape.
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      if (!neighbours && !shape.sees(ii, jj)) continue;
      d.distance[ii * n + jj] = d.distance[jj * n + ii] = (contour[jj] - contour[ii]).norm();
      d.first_step[ii * n + jj] = j;
      d.first_step[jj * n + ii] = i;
    }
  }
  for (int k = 0; k < n; ++k) {
    const double* row_k = &d.distance[static_cast<std::size_t>(k) * n];
    // Row k does not change in pass k (its distance to k is 0), so rows update independently.
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      double* row_i = &d.distance[static_cast<std::size_t>(i) * n];
      int* step_i = &d.first_step[static_cast<std::size_t>(i) * n];
      const double via = row_i[k];
      if (!std::isfinite(via)) continue;
      for (int j = 0; j < n; ++j) {
        if (via + row_k[j] < row_i[j]) row_i[j] = via + row_k[j], step_i[j] = step_i[k];
      }
    }
  }
  return d;
}

}  // namespace weft::engine
