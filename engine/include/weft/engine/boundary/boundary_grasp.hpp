// The regrasp at a garment's opening (seed 004, §IV-D): of every segment of length L along the 3D boundary,
// the one minimizing E = αE_curv + βE_dist + γE_dir (eqs. 1–4) over consecutive frames, then a pose from a
// RANSAC plane through the whole boundary. Coordinates are the robot's: z up, the table the plane z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

namespace weft::boundary {

struct GraspParams {
  double segment_length_m = 0.05;               // L: wider than the fingers that reach into the opening
  double alpha = 1.0, beta = 1.0, gamma = 1.0;  // eq. (1)
  bool left_hand = true;                        // v_des = (0, 0, 1) for the left hand, (0, 0, −1) for the right
  int segment_points = 10;                      // N: each segment resampled to this many points by arc length
  double ransac_inlier_m = 0.01;
  int ransac_iterations = 200;
  std::uint64_t seed = 1;         // RANSAC's sample choice
  double max_elevation_deg = 20;  // the approach deviates at most this from the table plane
  double reach_m = 0.07;          // the grasp point lies this far along the approach
};

struct Segment {
  std::vector<Eigen::Vector3d> points;  // p_1 … p_N, evenly spaced by arc length
  double energy = 0;
};

struct BoundaryGrasp {
  Segment segment;
  Eigen::Vector3d plane_normal;  // RANSAC plane through the boundary (unit)
  Eigen::Vector3d approach;      // unit, at most max_elevation_deg from the table plane
  Eigen::Vector3d orientation;   // unit, the segment's end points projected on the plane, ⟂ approach
  Eigen::Vector3d position;      // halfway between the end points plus reach_m along the approach
};

// Eq. (5): +1 when the boundary runs counter-clockwise in the x–z plane, −1 clockwise (0 for no area).
int rotation_direction(const std::vector<Eigen::Vector3d>& boundary);

// The segment of least E along the closed `boundary` (metres, in order); `previous` is the segment chosen in
// the frame before (E_dist is 0 without one). nullopt when the boundary is shorter than two segments.
std::optional<Segment> best_segment(const std::vector<Eigen::Vector3d>& boundary,
                                    const std::optional<Segment>& previous, const GraspParams& params);

// Indices (increasing) of the points within ransac_inlier_m of the plane through three of them that has
// most such points; seeded by params.seed. Throws weft::Error for fewer than 3 points or collinear ones.
std::vector<std::size_t> ransac_plane_inliers(const std::vector<Eigen::Vector3d>& points, const GraspParams& params);

// The unit normal of the plane with most points within ransac_inlier_m, refined by least squares over them.
Eigen::Vector3d ransac_plane_normal(const std::vector<Eigen::Vector3d>& points, const GraspParams& params);

// The whole regrasp: best segment along the plane's inliers, plane, approach (the plane normal turned to point along
// `into_opening`, then limited in elevation), orientation and position. nullopt as best_segment.
std::optional<BoundaryGrasp> boundary_grasp(const std::vector<Eigen::Vector3d>& boundary,
                                            const std::optional<Segment>& previous, const Eigen::Vector3d& into_opening,
                                            const GraspParams& params);

// The regrasp of a boundary seen by a camera: `boundary_camera` (camera frame, metres, in order, e.g. the
// detection's 3D polygon) moved into the robot frame by `camera_to_robot`; the hand reaches into the opening
// along the sensor's line of sight to it, the direction the opening shows itself in.
std::optional<BoundaryGrasp> boundary_grasp_seen(const std::vector<Eigen::Vector3d>& boundary_camera,
                                                 const Eigen::Isometry3d& camera_to_robot,
                                                 const std::optional<Segment>& previous, const GraspParams& params);

}  // namespace weft::boundary
