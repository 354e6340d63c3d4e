// The report of `weft trials --task coat-check`: seed 004's Table I layout (picked, boundary perceived,
// boundary regrasp, the whole §V-B sequence) with ours beside the paper's, the failures and the JSON.
#pragma once

#include <string>

#include "weft/harness/trials/coat_check_trials.hpp"

namespace weft::harness {

std::string coat_check_table(const CoatCheckSummary& summary);

// The keys of trials_json but by_type: task, seed, trials, successes, wilson95, stages, failures,
// disagreements, robot_s_mean, perception_share, fault_rate, wall_s, episode_wall_s_mean, detection
// (DetectionQuality's fields and false_positives), episodes.
std::string coat_check_json(const CoatCheckSummary& summary);

}  // namespace weft::harness
