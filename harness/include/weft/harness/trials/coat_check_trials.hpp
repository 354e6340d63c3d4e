// `weft trials --task coat-check`: independent coat-check episodes (seed 004 §V-B) run in parallel and
// tallied by stage and failure reason; engine_only counts episodes the engine judged rim held and truth
// did not, truth_only the other way.
#pragma once

#include <functional>
#include <vector>

#include "weft/harness/trials/coat_check_episode.hpp"
#include "weft/harness/trials/task_tally.hpp"
#include "weft/harness/trials/trial_run.hpp"

namespace weft::harness {

struct CoatCheckSummary : TaskTally {
  TrialOptions options;  // its task is coat-check; its garment types, forest and cache are not used
  std::vector<CoatCheckEpisodeResult> episodes;  // in schedule order
  double robot_s_mean = 0;
  double perception_share = 0;  // perception wall time over simulated robot time, all episodes together
  double wall_s = 0;
  double episode_wall_s_mean = 0;  // one episode on one core
};

// The episode specs of a run, in order. Throws weft::Error for another task, no trials or a rate outside [0, 1].
std::vector<CoatCheckEpisodeSpec> schedule_coat_check(const TrialOptions& options);

// `on_episode` (may be empty) is called, under a lock, as each episode ends.
CoatCheckSummary run_coat_check_trials(
    const TrialOptions& options, const std::function<void(int done, const CoatCheckEpisodeResult&)>& on_episode = {});

}  // namespace weft::harness
