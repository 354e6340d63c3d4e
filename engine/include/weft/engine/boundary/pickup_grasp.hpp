// The heuristic pick-up grasp for a knit cap lying on the table (seed 004 §V-B.2, eq. 6): grasped at a high
// point in the front part of the cap, so that it hangs with its opening visible. Coordinates are the robot's:
// z up, the table the plane z = 0.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace weft::boundary {

struct PickupParams {
  double min_height_m = 0.01;     // points above the table by more than this belong to objects, not the table
  double cluster_gap_m = 0.015;   // points closer than this belong to the same connected region
  double line_distance_m = 0.01;  // eq. (6)'s line picks the highest point within this distance of itself
  // The paper leaves to the user whether the opening points toward the robot or away; v_1 is turned to
  // point along this heading (x, y).
  Eigen::Vector2d opening_heading{0, -1};
};

struct PickupGrasp {
  Eigen::Vector3d position;         // the highest cap point within line_distance_m of the line r of eq. (6)
  Eigen::Vector3d approach;         // straight down
  Eigen::Vector3d orientation;      // −v_1, horizontal
  Eigen::Vector2d mean;             // μ of the cap's points (x, y)
  Eigen::Vector2d v1;               // principal axis, toward the opening
  double lambda1 = 0, lambda2 = 0;  // eigenvalues of the 2D covariance, λ_1 ≥ λ_2
  std::size_t cap_points = 0;       // size of the biggest connected region above the table
};

// Indices of the biggest connected region of `points` higher than min_height_m (regions linked by gaps of
// at most cluster_gap_m), in increasing order.
std::vector<std::size_t> biggest_region_above_table(const std::vector<Eigen::Vector3d>& points,
                                                    const PickupParams& params);

// The pick-up grasp of eq. (6) for the cap in `points` (a cloud of the table scene, robot frame). Throws
// weft::Error when no region above the table has points near the line, or for non-positive parameters.
PickupGrasp pickup_grasp(const std::vector<Eigen::Vector3d>& points, const PickupParams& params);

}  // namespace weft::boundary
