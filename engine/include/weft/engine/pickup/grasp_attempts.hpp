// The grasp check of the pick-up stage (seed 002 §III-D, §VII: "the maximum number of 3 retries"): after a
// lift, compare the depth image with the one before it; if hardly anything changed, the garment did not
// come up, and the next candidate is tried.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/engine/pickup/region_order.hpp"

namespace weft::engine {

struct GraspCheckParams {
  double min_mean_change_m = 0.004;  // mean |after − before| below this: the lift took nothing
  double depth_scale_m = 0.001;      // metres per depth unit
  int max_retries = 3;               // attempts after the first failed one
};

// Mean |after − before| in metres over pixels valid (non-zero) in both; 0 when no pixel is.
double mean_depth_change_m(ConstImageView<std::uint16_t> before, ConstImageView<std::uint16_t> after,
                           double depth_scale_m);

// Performs one grasp-and-lift at the candidate and returns the depth image seen after it (the robot or a
// test's simulation of it).
using GraspAndLook = std::function<Image<std::uint16_t>(const RankedGrasp&)>;

struct PickupOutcome {
  bool picked = false;
  int attempts = 0;               // lifts performed
  int picked_index = -1;          // index into the ranked list of the successful candidate
  std::vector<double> changes_m;  // the mean change after each attempt
};

// Tries the ranked candidates in order, at most 1 + max_retries of them, until a lift changes the scene by
// at least min_mean_change_m. Throws weft::Error for bad parameters or images of different sizes.
PickupOutcome pick_with_retries(ConstImageView<std::uint16_t> before, const std::vector<RankedGrasp>& ranked,
                                const GraspAndLook& grasp_and_look, const GraspCheckParams& params = {});

}  // namespace weft::engine
