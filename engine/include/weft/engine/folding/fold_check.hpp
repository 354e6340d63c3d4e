// Seed 002 §VI-C's check of a fold: does the garment's region have the predicted folded shape, wherever the
// manipulation moved it? The shape is placed first where the folded model's match puts it, then moved to
// the nearby rigid pose at which it overlaps the region most.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/folding/garment_outline.hpp"

namespace weft::folding {

struct FoldCheckParams {
  double max_shift_m = 0.05;      // the search's reach from the match's pose: a fold moves the garment ≤ 5 cm
  double max_turn_rad = 0.14;     // … and turns it ≤ 8°
  double finest_shift_m = 0.002;  // the search stops below a step of 2 mm (a pixel at 1.35 m is 2.6 mm)
};

struct FoldCheck {
  Eigen::Isometry2d motion = Eigen::Isometry2d::Identity();  // predicted shape → where it overlaps most
  double overlap = 0;                                        // IoU there
};

// The rigid motion within the params' reach of `start` that maximises the intersection over union of
// `mask` (0/255) with `predicted` moved by it, by a compass search (steps halved when no neighbour
// improves), deterministic. The vertex correspondence of a model match leaves a rectangle free to slide
// along its edges, so its pose alone places the shape centimetres off a region it fits.
FoldCheck check_fold(ConstImageView<std::uint8_t> mask, const std::vector<Eigen::Vector2d>& predicted,
                     const Eigen::Isometry2d& start, const TableCamera& camera, const FoldCheckParams& params = {});

}  // namespace weft::folding
