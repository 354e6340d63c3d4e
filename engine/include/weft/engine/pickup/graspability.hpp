// Graspability of ridge points (seed 002 §III-B): the volume of cloth inside a virtual jaw gripper aligned
// with the fold and lowered until it touches the surface; candidates whose opening would also take a
// neighbouring fold are rejected, the rest sorted from the most to the least graspable.
#pragma once

#include <vector>

#include "weft/core/image.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft::engine {

// A parallel-jaw gripper seen from above: two jaws `opening_m` apart across the fold, each `jaw_width_m`
// along it, that close over at most `jaw_depth_m` of cloth below their tips.
struct JawGripper {
  float opening_m = 0.05f;
  float jaw_width_m = 0.02f;
  float jaw_depth_m = 0.04f;
};

struct GraspabilityParams {
  JawGripper gripper;
  float metres_per_pixel = 0.002f;   // the height map's pixel size on the table (depth / focal length)
  float min_volume_m3 = 2e-6f;       // less than this inside the opening is not worth grasping
  float min_fold_height_m = 0.005f;  // a second crest this far above the jaws' contact is another fold
};

struct GraspCandidate {
  ridge::RidgePoint point;
  float height_m = 0;          // the height map at the point
  float contact_height_m = 0;  // where the lowered jaws first touch the surface
  float volume_m3 = 0;         // cloth between the jaws, above the contact and within the jaw depth
};

// The virtual gripper at one ridge point: jaws at ±opening/2 along the point's normal, lowered until one
// touches (the highest height under either jaw's footprint), and the volume of cloth between them above
// that contact, capped at jaw_depth. `folds` is false when the profile across the opening has two crests
// standing min_fold_height above the contact (the gripper would take two folds). NaN heights count as the
// table (0).
struct GripperPlacement {
  GraspCandidate candidate;
  bool single_fold = true;
};
GripperPlacement place_gripper(ConstImageView<float> height, const ridge::RidgePoint& point,
                               const GraspabilityParams& params);

// place_gripper at every point; keeps single-fold placements with at least min_volume, most graspable
// first (ties: the order given). Throws weft::Error for non-positive sizes.
std::vector<GraspCandidate> rank_by_graspability(ConstImageView<float> height,
                                                 const std::vector<ridge::RidgePoint>& points,
                                                 const GraspabilityParams& params = {});

}  // namespace weft::engine
