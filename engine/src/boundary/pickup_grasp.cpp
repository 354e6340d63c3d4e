// Pick-up grasp of seed 004 §V-B.2: the cap is the biggest connected region above the table; a 2D PCA of its
// points gives the line r of eq. (6), and the highest point near that line is grasped from above.
#include "weft/engine/boundary/pickup_grasp.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "weft/core/error.hpp"

namespace weft::boundary {
namespace {

using CellKey = std::uint64_t;

// A grid of cells of the cluster gap: neighbours of a point lie in its cell or the 26 around it.
CellKey cell_of(const Eigen::Vector3d& p, double size) {
  const auto c = [size](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / size)) + (1 << 20)) & 0x1FFFFF;
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

CellKey shifted(CellKey key, int dx, int dy, int dz) {
  const auto field = [key](int shift) { return static_cast<std::int64_t>((key >> shift) & 0x1FFFFF); };
  const auto pack = [](std::int64_t v, int shift) { return (static_cast<std::uint64_t>(v) & 0x1FFFFF) << shift; };
  return pack(field(42) + dx, 42) | pack(field(21) + dy, 21) | pack(field(0) + dz, 0);
}

// The connected region (breadth first over the grid) that contains `seed`; marks its points in `taken`.
std::vector<std::size_t> grow_region(const std::vector<Eigen::Vector3d>& points, std::size_t seed,
                                     const std::unordered_map<CellKey, std::vector<std::size_t>>& grid, double gap,
                                     std::vector<char>& taken) {
  std::vector<std::size_t> region{seed};
  taken[seed] = 1;
  for (std::size_t head = 0; head < region.size(); ++head) {
    const Eigen::Vector3d& p = points[region[head]];
    const CellKey key = cell_of(p, gap);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(shifted(key, dx, dy, dz));
          if (it == grid.end()) continue;
          for (std::size_t j : it->second)
            if (!taken[j] && (points[j] - p).squaredNorm() <= gap * gap) taken[j] = 1, region.push_back(j);
        }
  }
  return region;
}

}  // namespace

std::vector<std::size_t> biggest_region_above_table(const std::vector<Eigen::Vector3d>& points,
                                                    const PickupParams& params) {
  require(params.cluster_gap_m > 0, ErrorCode::invalid_argument,
          "pick-up grasp: cluster gap " + std::to_string(params.cluster_gap_m) + " m (must be > 0)");
  std::unordered_map<CellKey, std::vector<std::size_t>> grid;
  std::vector<char> taken(points.size(), 1);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite() && points[i].z() > params.min_height_m) {
      grid[cell_of(points[i], params.cluster_gap_m)].push_back(i);
      taken[i] = 0;
    }
  std::vector<std::size_t> biggest;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!taken[i]) {
      std::vector<std::size_t> region = grow_region(points, i, grid, params.cluster_gap_m, taken);
      if (region.size() > biggest.size()) biggest = std::move(region);
    }
  std::sort(biggest.begin(), biggest.end());
  return biggest;
}

PickupGrasp pickup_grasp(const std::vector<Eigen::Vector3d>& points, const PickupParams& params) {
  require(params.line_distance_m > 0 && params.opening_heading.norm() > 0, ErrorCode::invalid_argument,
          "pick-up grasp: line distance must be > 0 and the opening heading non-zero");
  const std::vector<std::size_t> cap = biggest_region_above_table(points, params);
  require(cap.size() >= 3, ErrorCode::invalid_argument,
          "pick-up grasp: " + std::to_string(cap.size()) + " points above the table (needs 3)");
  PickupGrasp g;
  g.cap_points = cap.size();
  // The 2D PCA, vertical coordinates omitted.
  g.mean.setZero();
  for (std::size_t i : cap) g.mean += points[i].head<2>();
  g.mean /= static_cast<double>(cap.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (std::size_t i : cap) covariance += (points[i].head<2>() - g.mean) * (points[i].head<2>() - g.mean).transpose();
  covariance /= static_cast<double>(cap.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  g.lambda1 = solver.eigenvalues()(1);
  g.lambda2 = solver.eigenvalues()(0);
  g.v1 = solver.eigenvectors().col(1).normalized();
  if (g.v1.dot(params.opening_heading) < 0) g.v1 = -g.v1;
  const Eigen::Vector2d v2(-g.v1.y(), g.v1.x());
  // Eq. (6): r = μ + ½√λ_1 v_1 + t v_2, a line across the cap in its front part.
  const Eigen::Vector2d on_line = g.mean + 0.5 * std::sqrt(std::max(0.0, g.lambda1)) * g.v1;
  const std::size_t none = points.size();
  std::size_t highest = none;
  for (std::size_t i : cap) {
    const double off_line = std::abs(g.v1.dot(points[i].head<2>() - on_line));
    if (off_line <= params.line_distance_m && (highest == none || points[i].z() > points[highest].z())) highest = i;
  }
  require(highest != none, ErrorCode::invalid_argument, "pick-up grasp: no cap point near the line of eq. (6)");
  g.position = points[highest];
  g.approach = -Eigen::Vector3d::UnitZ();
  g.orientation = Eigen::Vector3d(-g.v1.x(), -g.v1.y(), 0);
  return g;
}

}  // namespace weft::boundary
