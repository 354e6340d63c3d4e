// Grasp check by depth difference, with retries (see the header).
#include "weft/engine/pickup/grasp_attempts.hpp"

#include <cmath>
#include <cstdlib>

#include "weft/core/error.hpp"

namespace weft::engine {

double mean_depth_change_m(ConstImageView<std::uint16_t> before, ConstImageView<std::uint16_t> after,
                           double depth_scale_m) {
  require(before.width == after.width && before.height == after.height, ErrorCode::size_mismatch,
          "grasp check compares a " + describe_size(before) + " depth image with a " + describe_size(after) + " one");
  double total = 0;
  long long count = 0;
  for (int y = 0; y < before.height; ++y) {
    for (int x = 0; x < before.width; ++x) {
      const int b = before.at(x, y), a = after.at(x, y);
      if (a == 0 || b == 0) continue;
      total += std::abs(a - b);
      ++count;
    }
  }
  return count == 0 ? 0.0 : total / static_cast<double>(count) * depth_scale_m;
}

PickupOutcome pick_with_retries(ConstImageView<std::uint16_t> before, const std::vector<RankedGrasp>& ranked,
                                const GraspAndLook& grasp_and_look, const GraspCheckParams& params) {
  require(params.max_retries >= 0 && params.min_mean_change_m > 0 && params.depth_scale_m > 0,
          ErrorCode::invalid_argument, "grasp check needs retries ≥ 0 and positive thresholds");
  require(static_cast<bool>(grasp_and_look), ErrorCode::invalid_argument, "grasp check needs a grasp action");
  PickupOutcome outcome;
  const int tries = std::min<int>(static_cast<int>(ranked.size()), 1 + params.max_retries);
  for (int i = 0; i < tries; ++i) {
    const Image<std::uint16_t> after = grasp_and_look(ranked[i]);
    ++outcome.attempts;
    const double change = mean_depth_change_m(before, after.view(), params.depth_scale_m);
    outcome.changes_m.push_back(change);
    if (change >= params.min_mean_change_m) {
      outcome.picked = true;
      outcome.picked_index = i;
      break;
    }
  }
  return outcome;
}

}  // namespace weft::engine
