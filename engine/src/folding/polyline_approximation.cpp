// Optimal polyline approximation of an open curve by dynamic programming (polyline_approximation.hpp): the
// error of one side in O(1) from prefix sums of the coordinates and their products.
#include "weft/engine/folding/polyline_approximation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "weft/core/error.hpp"

namespace weft::folding {
namespace {

// Prefix sums over an open curve q_0 … q_{n−1}, for the squared distances of q_{i+1} … q_{j−1} to the line
// through q_i and q_j.
class SideError {
 public:
  explicit SideError(const std::vector<Eigen::Vector2d>& q) : q_(q) {
    const std::size_t n = q.size();
    sx_.assign(n + 1, 0), sy_.assign(n + 1, 0), sxx_.assign(n + 1, 0), syy_.assign(n + 1, 0), sxy_.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      sx_[i + 1] = sx_[i] + q[i].x(), sy_[i + 1] = sy_[i] + q[i].y();
      sxx_[i + 1] = sxx_[i] + q[i].x() * q[i].x(), syy_[i + 1] = syy_[i] + q[i].y() * q[i].y();
      sxy_[i + 1] = sxy_[i] + q[i].x() * q[i].y();
    }
  }
  double operator()(int i, int j) const {
    if (j - i < 2) return 0;
    const Eigen::Vector2d d = q_[j] - q_[i];
    const double length = d.norm();
    const int a = i + 1, b = j;  // the skipped points [a, b)
    const double count = b - a;
    const double x = sx_[b] - sx_[a], y = sy_[b] - sy_[a];
    const double xx = sxx_[b] - sxx_[a], yy = syy_[b] - syy_[a], xy = sxy_[b] - sxy_[a];
    if (length < 1e-12) {  // a degenerate side: distances to the point itself
      const Eigen::Vector2d p = q_[i];
      return xx + yy - 2 * (p.x() * x + p.y() * y) + count * p.squaredNorm();
    }
    const double nx = -d.y() / length, ny = d.x() / length, c = nx * q_[i].x() + ny * q_[i].y();
    const double e = nx * nx * xx + 2 * nx * ny * xy + ny * ny * yy - 2 * c * (nx * x + ny * y) + c * c * count;
    return std::max(0.0, e);
  }

 private:
  const std::vector<Eigen::Vector2d>& q_;
  std::vector<double> sx_, sy_, sxx_, syy_, sxy_;
};

// The best `k` sides for the open curve q_0 … q_{n−1} from q_0 to q_{n−1}: the indices of the k vertices
// q_0 and the k − 1 inner ones (q_{n−1} is q_0 of the closed contour again). Returns the error too.
std::pair<double, std::vector<int>> best_open_polyline(const std::vector<Eigen::Vector2d>& q, int k) {
  const int n = static_cast<int>(q.size());
  const SideError error(q);
  constexpr double none = std::numeric_limits<double>::infinity();
  // cost[s][j]: the best s sides from q_0 to q_j; from[s][j] the vertex before q_j.
  std::vector<std::vector<double>> cost(static_cast<std::size_t>(k) + 1,
                                        std::vector<double>(static_cast<std::size_t>(n), none));
  std::vector<std::vector<int>> from(static_cast<std::size_t>(k) + 1,
                                     std::vector<int>(static_cast<std::size_t>(n), -1));
  cost[0][0] = 0;
  for (int s = 1; s <= k; ++s) {
    for (int j = s; j < n; ++j) {
      for (int i = s - 1; i < j; ++i) {
        if (cost[s - 1][i] == none) continue;
        const double c = cost[s - 1][i] + error(i, j);
        if (c < cost[s][j]) cost[s][j] = c, from[s][j] = i;
      }
    }
  }
  std::vector<int> vertices(static_cast<std::size_t>(k));
  int j = n - 1;
  for (int s = k; s >= 1; --s) {
    j = from[s][j];
    vertices[static_cast<std::size_t>(s - 1)] = j;
  }
  return {cost[k][n - 1], vertices};
}

}  // namespace

double approximation_error(const std::vector<Eigen::Vector2d>& contour, const std::vector<int>& indices) {
  const int n = static_cast<int>(contour.size()), k = static_cast<int>(indices.size());
  double total = 0;
  for (int v = 0; v < k; ++v) {
    const int a = indices[static_cast<std::size_t>(v)], b = indices[static_cast<std::size_t>((v + 1) % k)];
    std::vector<Eigen::Vector2d> side;
    for (int i = a;; i = (i + 1) % n) {
      side.push_back(contour[static_cast<std::size_t>(i)]);
      if (i == b && side.size() > 1) break;
    }
    total += SideError(side)(0, static_cast<int>(side.size()) - 1);
  }
  return total;
}

std::vector<int> approximate_polygon(const std::vector<Eigen::Vector2d>& contour, const PolylineParams& params) {
  require(params.points >= 3 && params.starts >= 1 && params.max_samples >= params.points, ErrorCode::invalid_argument,
          "polyline approximation: needs at least 3 points, 1 start and max_samples ≥ points");
  require(static_cast<int>(contour.size()) >= params.points, ErrorCode::invalid_argument,
          "polyline approximation: the contour has fewer points than the polygon asked for");
  for (const auto& p : contour)
    require(p.allFinite(), ErrorCode::invalid_argument, "polyline approximation: a contour point is not finite");
  const int n = static_cast<int>(contour.size());
  const int step = (n + params.max_samples - 1) / params.max_samples;  // even subsampling
  std::vector<int> samples;
  for (int i = 0; i < n; i += step) samples.push_back(i);
  const int m = static_cast<int>(samples.size());
  std::mt19937_64 random(params.seed);
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> result;
  for (int s = 0; s < params.starts; ++s) {
    int cut = static_cast<int>(random() % static_cast<std::uint64_t>(m));
    // The cut is always a vertex of the open curve's polyline; a second pass cut at a vertex the first pass
    // chose (half way round) frees it, so a cut that fell mid-side costs nothing.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<Eigen::Vector2d> open;
      for (int i = 0; i <= m; ++i)
        open.push_back(contour[static_cast<std::size_t>(samples[static_cast<std::size_t>((cut + i) % m)])]);
      const auto [error, vertices] = best_open_polyline(open, params.points);
      if (error < best) {
        best = error;
        result.clear();
        for (int v : vertices) result.push_back(samples[static_cast<std::size_t>((cut + v) % m)]);
      }
      cut = (cut + vertices[vertices.size() / 2]) % m;
    }
  }
  std::rotate(result.begin(), std::min_element(result.begin(), result.end()), result.end());  // contour order
  return result;
}

}  // namespace weft::folding
