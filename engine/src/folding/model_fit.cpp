// Algorithm 3 of seed 002 (model_fit.hpp). Indices here are 0-based: the paper's p̄_1 is point 0 of the
// shifted contour and its w_1 … w_M are vertices 0 … M−1.
#include "weft/engine/folding/model_fit.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {
constexpr double none = std::numeric_limits<double>::infinity();

double minus_log_normal(double x, double mean, double sd) {
  const double z = (x - mean) / sd;
  return 0.5 * z * z + std::log(sd * std::sqrt(2 * std::numbers::pi));
}

// The local costs of eqs. (11)–(13) over the unshifted points.
struct LocalCosts {
  int n = 0, m = 0;
  std::vector<double> vertex;   // W[v][i][j][k]
  std::vector<double> edge;     // E[v][j][k]
  std::vector<double> segment;  // S[j][k]: the points strictly between j and k, going forward round the contour

  double w(int v, int i, int j, int k) const { return vertex[((static_cast<std::size_t>(v) * n + i) * n + j) * n + k]; }
  double e(int v, int j, int k) const { return edge[(static_cast<std::size_t>(v) * n + j) * n + k]; }
  double s(int j, int k) const { return segment[static_cast<std::size_t>(j) * n + k]; }
};

LocalCosts local_costs(const std::vector<Eigen::Vector2d>& p, const PolygonModel& model,
                       const ModelFitWeights& weights) {
  LocalCosts c;
  c.n = static_cast<int>(p.size()), c.m = model.vertices();
  const int n = c.n, m = c.m;
  double perimeter = 0;
  for (int i = 0; i < n; ++i)
    perimeter += (p[static_cast<std::size_t>((i + 1) % n)] - p[static_cast<std::size_t>(i)]).norm();
  c.vertex.resize(static_cast<std::size_t>(m) * n * n * n);
  c.edge.resize(static_cast<std::size_t>(m) * n * n);
  c.segment.resize(static_cast<std::size_t>(n) * n);
  for (int v = 0; v < m; ++v) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double length = (p[static_cast<std::size_t>(j)] - p[static_cast<std::size_t>(i)]).norm() / perimeter;
        c.edge[(static_cast<std::size_t>(v) * n + i) * n + j] =
            weights.edge * minus_log_normal(length, model.length_mean[static_cast<std::size_t>(v)],
                                            model.length_sd[static_cast<std::size_t>(v)]);
        for (int k = 0; k < n; ++k) {
          const double angle = inner_angle(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)],
                                           p[static_cast<std::size_t>(k)]);
          c.vertex[((static_cast<std::size_t>(v) * n + i) * n + j) * n + k] =
              weights.vertex * minus_log_normal(angle, model.angle_mean_rad[static_cast<std::size_t>(v)],
                                                model.angle_sd_rad[static_cast<std::size_t>(v)]);
        }
      }
    }
  }
  // Eq. (13): an unmatched point and its two sides should make a straight angle, N(π, π²/16).
  std::vector<double> straight(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double angle = inner_angle(p[static_cast<std::size_t>((i + n - 1) % n)], p[static_cast<std::size_t>(i)],
                                     p[static_cast<std::size_t>((i + 1) % n)]);
    straight[static_cast<std::size_t>(i)] =
        weights.segment * minus_log_normal(angle, std::numbers::pi, std::numbers::pi / 4);
  }
  for (int j = 0; j < n; ++j) {
    double sum = 0;
    for (int step = 1; step < n; ++step) {
      const int k = (j + step) % n;
      c.segment[static_cast<std::size_t>(j) * n + k] = sum;
      sum += straight[static_cast<std::size_t>(k)];
    }
    c.segment[static_cast<std::size_t>(j) * n + j] = sum;  // all the way round
  }
  return c;
}

// Algorithm 3 for one shift and one r (the shifted point mapped to w_M): T[v][j][k] is the cost of matching
// the shifted points 0 … k−1 to vertices 0 … v with point j on w_v and point k on w_{v+1}. Returns
// T̄^M_{r,1} and, through `parent`, the argmin i of each entry.
class Mapping {
 public:
  Mapping(const LocalCosts& c, int shift) : c_(c), shift_(shift), n_(c.n), m_(c.m) {
    t_.assign(static_cast<std::size_t>(m_) * n_ * n_, none);
    parent_.assign(t_.size(), -1);
  }

  double solve(int r) {
    std::fill(t_.begin(), t_.end(), none);
    r_ = r;
    // T̄²: w_1 at point 0, w_2 at j, w_3 at k, and the closing edge w_M w_1 from r to 0. (The paper writes
    // Ē¹_{r,1} for that edge; it is the edge of w_M.)
    for (int j = 1; j < r; ++j) {
      for (int k = j + 1; k <= r; ++k) {
        at(1, j, k) =
            w(0, r, 0, j) + w(1, 0, j, k) + e(m_ - 1, r, 0) + e(0, 0, j) + e(1, j, k) + s(r, 0) + s(0, j) + s(j, k);
      }
    }
    for (int v = 2; v <= m_ - 2; ++v) {
      for (int j = v; j < r; ++j) {
        for (int k = j + 1; k <= r; ++k) {
          double best = none;
          int from = -1;
          for (int i = v - 1; i < j; ++i) {
            const double cost = at(v - 1, i, j) + w(v, i, j, k);
            if (cost < best) best = cost, from = i;
          }
          if (from < 0) continue;
          at(v, j, k) = best + e(v, j, k) + s(j, k);
          parent_[index(v, j, k)] = from;
        }
      }
    }
    double best = none;
    last_ = -1;
    for (int i = m_ - 2; i < r; ++i) {
      const double cost = at(m_ - 2, i, r) + w(m_ - 1, i, r, 0);
      if (cost < best) best = cost, last_ = i;
    }
    return best;
  }

  // The unshifted point of each vertex for the last solve().
  std::vector<int> points() const {
    std::vector<int> shifted(static_cast<std::size_t>(m_));
    shifted[0] = 0;
    shifted[static_cast<std::size_t>(m_ - 1)] = r_;
    int j = last_, k = r_;
    for (int v = m_ - 2; v >= 1; --v) {
      shifted[static_cast<std::size_t>(v)] = j;
      const int i = v >= 2 ? parent_[index(v, j, k)] : 0;
      k = j, j = i;
    }
    for (int& p : shifted) p = (p + shift_) % n_;
    return shifted;
  }

 private:
  std::size_t index(int v, int j, int k) const { return (static_cast<std::size_t>(v) * n_ + j) * n_ + k; }
  double& at(int v, int j, int k) { return t_[index(v, j, k)]; }
  int u(int i) const { return (i + shift_) % n_; }  // a shifted index in the unshifted contour
  double w(int v, int i, int j, int k) const { return c_.w(v, u(i), u(j), u(k)); }
  double e(int v, int j, int k) const { return c_.e(v, u(j), u(k)); }
  double s(int j, int k) const { return c_.s(u(j), u(k)); }

  const LocalCosts& c_;
  int shift_, n_, m_, r_ = 0, last_ = -1;
  std::vector<double> t_;
  std::vector<int> parent_;
};

}  // namespace

ModelFit fit_model(const std::vector<Eigen::Vector2d>& points, const PolygonModel& model,
                   const ModelFitWeights& weights) {
  const int n = static_cast<int>(points.size()), m = model.vertices();
  require(m >= 3, ErrorCode::invalid_argument, "model fit: the model needs at least 3 vertices");
  require(n > m, ErrorCode::invalid_argument,
          "model fit: the contour needs more points (" + std::to_string(n) + ") than the model has vertices (" +
              std::to_string(m) + ")");
  for (const auto& p : points)
    require(p.allFinite(), ErrorCode::invalid_argument, "model fit: a contour point is not finite");
  require(signed_area(points) > 0, ErrorCode::invalid_argument, "model fit: the contour is not counter-clockwise");
  const LocalCosts costs = local_costs(points, model, weights);
  ModelFit fit;
  fit.cost = none;
  int best_shift = 0, best_r = 0;
  for (int shift = 0; shift < n; ++shift) {
    Mapping mapping(costs, shift);
    for (int r = m - 1; r < n; ++r) {
      const double cost = mapping.solve(r);
      if (cost < fit.cost) fit.cost = cost, best_shift = shift, best_r = r;
    }
  }
  require(std::isfinite(fit.cost), ErrorCode::invalid_argument,
          "model fit: no mapping of the contour has a finite cost");
  Mapping mapping(costs, best_shift);
  mapping.solve(best_r);
  fit.point_of_vertex = mapping.points();
  for (int p : fit.point_of_vertex) fit.vertices.push_back(points[static_cast<std::size_t>(p)]);
  return fit;
}

}  // namespace weft::folding
