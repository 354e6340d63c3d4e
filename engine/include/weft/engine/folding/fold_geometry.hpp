// A g-fold on the table plane (seed 002 §VI-C, after van den Berg et al.): the fold line, which side of it
// is lifted over, the garment polygon it predicts (the folded model's shape, Fig. 11), where to grasp, and
// how much an observed mask overlaps a predicted shape.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace weft::folding {

struct FoldLine {
  Eigen::Vector2d point;      // on the line (table coordinates, metres)
  Eigen::Vector2d direction;  // along it
  Eigen::Vector2d flap;       // a point on the side that is lifted and laid over
};

// Whether `p` lies strictly on the flap's side of the line.
bool on_flap_side(const FoldLine& line, const Eigen::Vector2d& p);
Eigen::Vector2d mirror(const FoldLine& line, const Eigen::Vector2d& p);

// The outline of a counter-clockwise `polygon` after the fold: the part on the flap's side mirrored across
// the line, joined with the part that stays (rasterized at `cell_m`, traced, and simplified to within
// `tolerance_m`), counter-clockwise. Empty when nothing of the polygon stays. Throws weft::Error for a
// degenerate line or a polygon of fewer than 3 points.
std::vector<Eigen::Vector2d> fold_polygon(const std::vector<Eigen::Vector2d>& polygon, const FoldLine& line,
                                          double cell_m = 0.002, double tolerance_m = 0.01);

// The vertices of `polygon` to grasp for the fold (at most two, one per arm): the flap vertex farthest from
// the line, and of those at least `min_reach_m` from the line the one with the largest product of its
// distance from the first along the line and its own distance from the line. Seed 002 §VI-C picks grasps
// that keep the hanging part immobilized: a far part of the flap no gripper holds (a T-shirt's hem corner
// when both grasps are on its sleeve) is dragged across the table instead of being folded, and a part near
// the line (the shorts' crotch) hangs short and needs none. Empty when no vertex is on the flap's side.
std::vector<Eigen::Vector2d> fold_grasps(const std::vector<Eigen::Vector2d>& polygon, const FoldLine& line,
                                         double min_reach_m = 0.03);

// The rotation and translation that best take `from` onto `to` (corresponding points, least squares: the 2D
// Kabsch solution). Throws weft::Error for fewer than 2 pairs or different counts.
Eigen::Isometry2d rigid_alignment(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to);

FoldLine transformed(const FoldLine& line, const Eigen::Isometry2d& motion);

}  // namespace weft::folding
