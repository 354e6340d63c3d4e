// The laid garment's outer contour on the table (seed 002 §V, Algorithm 2's C_g and C_t): the cloth mask,
// its outer border traced, and the border resampled to N_c points evenly spaced along it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/perception/contour_types.hpp"
#include "weft/engine/perception/depth_frame.hpp"
#include "weft/engine/perception/table_plane.hpp"

namespace weft::engine {

struct TableContourParams {
  float min_height_m = 0.006f;  // cloth is what stands this far above the table plane
  int points = 240;             // seed 002 §VII-B: contours of N_c = 240 points
  // Where the garment may lie (world x, y), e.g. the robot's folding area: cloth outside it (the rest of the
  // pile) is not part of the mask. None: the whole view.
  std::optional<Eigen::AlignedBox2d> area;
};

// The outer border of the largest 8-connected region of non-zero pixels (Suzuki–Abe border following,
// cv::findContours; §VI-A traces the same border by Moore's algorithm), as pixel (x, y). Empty when the
// mask has no region of at least three pixels.
std::vector<Eigen::Vector2i> outer_border(ConstImageView<std::uint8_t> mask);

// `polyline` (closed) resampled to `points` points at equal arc-length steps from its first point. Throws
// weft::Error for fewer than 3 points, a contour of zero length or points < 3.
Contour2 resample_closed(const Contour2& polyline, int points);

// The same contour, counter-clockwise (positive signed area), starting at the same point.
Contour2 counter_clockwise(Contour2 contour);

// C_g of a garment region found otherwise (e.g. by colour, seed 002 §VI-A, which sees cloth lying too flat
// for its height to show): the outer border of `mask`'s largest region, each border pixel's point of `cloud`
// (those with depth) taken to the world by `camera_to_world`, resampled to `points` points, counter-clockwise.
// Empty when fewer than three border pixels have depth. Throws weft::Error when the sizes differ.
Contour2 mask_contour(ConstImageView<std::uint8_t> mask, const OrganizedCloud& cloud,
                      const Eigen::Isometry3d& camera_to_world, int points);

// C_g from a frame of the table camera: pixels more than min_height_m above `table` (and inside the params'
// area, if any) form the mask; each
// point of its outer border is taken to the world frame by `camera_to_world` and its (x, y) kept (the
// table is the world's z = 0). Counter-clockwise seen from above, `points` points. Empty when no cloth is
// seen.
Contour2 table_contour(const DepthFrame& frame, const TablePlane& table, const Eigen::Isometry3d& camera_to_world,
                       const TableContourParams& params = {});

}  // namespace weft::engine
