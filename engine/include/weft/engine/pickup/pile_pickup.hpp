// Picking one garment from a pile (seed 002 §III): table plane and height map, multiscale ridges, sparse
// ridge points moved onto the fold's top, virtual-gripper graspability, texture segments, region order and
// reachability, giving the ranked grasps that the robot tries (with grasp_attempts.hpp's check) top to bottom.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "weft/engine/perception/depth_frame.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/engine/pickup/crest_refinement.hpp"
#include "weft/engine/pickup/graspability.hpp"
#include "weft/engine/pickup/region_order.hpp"
#include "weft/engine/pickup/texture_segmentation.hpp"
#include "weft/engine/robot/workspace_box.hpp"
#include "weft/kernels/backend.hpp"
#include "weft/kernels/ridge.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft::engine {

struct PileGraspParams {
  TablePlaneParams table;
  ridge::Params ridge;
  float min_ridge_response_m = 0.002f;  // non-maxima with a weaker response are not ridges
  ridge::PruneParams prune;
  // Pruned points move to the fold's top on the height map (metres). A step over 4 mm between profile samples
  // half a pixel (≈ 1 mm at 1 m) apart is steeper than 75°: a layer's edge over the one below, not a flank.
  // The top is the middle of its 2 mm cap (two of the depth's whole-millimetre steps), which the profile must
  // span ±3σ to hold on broad tops. Its fold_half_length_px and straight_within_px are set by
  // crest_params.
  ridge::CrestRefineParams crest{
      .half_window_sigmas = 3.0f, .smoothing_px = 1.0f, .cliff = 0.004f, .cap_depth = 0.002f};
  float crest_straight_m = 0.001f;  // over the jaw's width, the crest stays within this of a straight line
  GraspabilityParams graspability;  // its metres_per_pixel is replaced by the table's (distance / fx)
  TextureSegmentationParams texture;
  int region_border_px = 6;  // texture segments: a candidate this near another region is dropped (§III-C)
  // Segments of the height map border along the very folds the candidates lie on, so the border rule
  // drops the crests themselves: on 120 tuning piles (seeds 3 and 5) 6 px left 10 more piles without any
  // candidate than 0 px, and two garments were grasped together as often (9 and 8 times).
  int height_region_border_px = 0;
  WorkspaceBox workspace;
  // When set, decides reachability instead of the workspace box: the robot loop asks its arm's inverse
  // kinematics (seed 002 §III-B) whether it can grasp at this camera-frame point.
  std::function<bool(const Eigen::Vector3f& camera_point)> reachable;
};

struct PileGraspSelection {
  TablePlane table;
  Image<float> height;                    // metres above the table, NaN where the sensor had nothing
  Image<float> ridge_maps;                // weft::ridge::filter's planes
  Image<std::uint8_t> ridges;             // after non-maxima suppression
  std::vector<ridge::RidgePoint> points;  // pruned candidates, moved onto the crest (refine_to_crest)
  Segmentation segments;
  std::vector<RankedGrasp> grasps;  // reachable, in the order to try them
  int unreachable = 0;              // ranked candidates outside the workspace box (or not reachable)
};

// The crest refinement's parameters for a height map whose pixels span metres_per_pixel on the table:
// params.crest with the fold's half length and straightness in pixels (the jaws' half width, crest_straight_m).
ridge::CrestRefineParams crest_params(const PileGraspParams& params, float metres_per_pixel);

// The whole selection on one frame. `texture` is the image to segment (grey levels of the RGB image, same
// size as the depth); when it is empty the height map is segmented instead (a depth-only sensor).
PileGraspSelection select_pile_grasps(const DepthFrame& frame, ConstImageView<float> texture,
                                      const PileGraspParams& params = {}, const ExecutionContext& ctx = {});

}  // namespace weft::engine
