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

// Issue 21 part 4, on the held caps of the episodes: how often the detection gave a polygon, how far its
// corners lie from the mesh rim, and how many polygons were off it (false positives: folds and dents).
struct DetectionQuality {
  int held_caps = 0;              // episodes whose cap was picked and looked at
  int found = 0;                  // of them, those whose looks gave a 3D polygon
  int on_rim = 0;                 // of those, within truth's tolerance of the rim
  double median_mean_m = 0;       // over the found polygons: the median of their corners' mean distance to the rim
  double p90_mean_m = 0;          // … and its 90th percentile
  double median_rim_covered = 0;  // over the polygons on the rim: the median share of the rim they trace
};

DetectionQuality detection_quality(const std::vector<CoatCheckEpisodeResult>& episodes);

struct CoatCheckSummary : TaskTally {
  TrialOptions options;  // its task is coat-check; its garment types, forest and cache are not used
  std::vector<CoatCheckEpisodeResult> episodes;  // in schedule order
  DetectionQuality detection;
};

// The episode specs of a run, in order. Throws weft::Error for another task, no trials or a rate outside [0, 1].
std::vector<CoatCheckEpisodeSpec> schedule_coat_check(const TrialOptions& options);

// `on_episode` (may be empty) is called, under a lock, as each episode ends.
CoatCheckSummary run_coat_check_trials(
    const TrialOptions& options, const std::function<void(int done, const CoatCheckEpisodeResult&)>& on_episode = {});

}  // namespace weft::harness
