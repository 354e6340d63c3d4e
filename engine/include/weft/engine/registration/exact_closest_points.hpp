// Exact closest points on a triangle mesh with Embree's BVH (rtcPointQuery and weft's own
// closest-point-on-triangle callback): the reference that the fast-swept field and the grid-based ICP are
// measured against, and the exact-closest-point ICP of the benchmarks.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "weft/core/distance_field.hpp"
#include "weft/core/mesh.hpp"

namespace weft::engine {

class ExactClosestPoints {
 public:
  // Builds the BVH of `target` (weft::validate'd, at least one triangle); throws weft::Error otherwise or
  // when Embree cannot start.
  explicit ExactClosestPoints(const TriangleMesh& target);
  ~ExactClosestPoints();
  ExactClosestPoints(const ExactClosestPoints&) = delete;
  ExactClosestPoints& operator=(const ExactClosestPoints&) = delete;

  // The closest point of the mesh to p (NaN for a NaN p). Thread-safe.
  Eigen::Vector3f closest(const Eigen::Vector3f& p) const;
  // closest() of every point, shared among `threads` threads (0: every core).
  std::vector<Eigen::Vector3f> closest(const std::vector<Eigen::Vector3f>& points, int threads = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The field on `grid` with exact closest points at every grid point.
DistanceField exact_distance_field(const TriangleMesh& target, const GridSpec& grid, int threads = 0);

}  // namespace weft::engine
