// Scheduling, running and tallying coat-check trials (coat_check_trials.hpp).
#include "weft/harness/trials/coat_check_trials.hpp"

#include <algorithm>
#include <chrono>

#include "weft/core/error.hpp"
#include "weft/harness/trials/parallel_episodes.hpp"

namespace weft::harness {

namespace {

// The value `share` of the way up the sorted values (0 for none).
double quantile(std::vector<double> values, double share) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(share * static_cast<double>(values.size())))];
}

}  // namespace

DetectionQuality detection_quality(const std::vector<CoatCheckEpisodeResult>& episodes) {
  DetectionQuality q;
  std::vector<double> distances, covered;
  for (const CoatCheckEpisodeResult& e : episodes) {
    if (!e.held_up) continue;
    ++q.held_caps;
    if (!e.boundary_found) continue;
    ++q.found;
    q.on_rim += e.truth.boundary.perceived ? 1 : 0;
    distances.push_back(e.truth.boundary.mean_m);
    if (e.truth.boundary.perceived) covered.push_back(e.truth.boundary.rim_covered);
  }
  q.median_mean_m = quantile(distances, 0.5);
  q.p90_mean_m = quantile(distances, 0.9);
  q.median_rim_covered = quantile(covered, 0.5);
  return q;
}

std::vector<CoatCheckEpisodeSpec> schedule_coat_check(const TrialOptions& o) {
  require(o.task == "coat-check", ErrorCode::invalid_argument, "coat-check trials: the task is '" + o.task + "'");
  require_run_options(o);
  std::vector<CoatCheckEpisodeSpec> specs(static_cast<std::size_t>(o.trials));
  for (int i = 0; i < o.trials; ++i)
    specs[static_cast<std::size_t>(i)] = {episode_seed(o.seed, i), o.fault_rate, o.vertex_spacing_m};
  return specs;
}

CoatCheckSummary run_coat_check_trials(const TrialOptions& options,
                                       const std::function<void(int done, const CoatCheckEpisodeResult&)>& on_episode) {
  const std::vector<CoatCheckEpisodeSpec> specs = schedule_coat_check(options);
  const auto start = std::chrono::steady_clock::now();
  CoatCheckSummary summary;
  summary.options = options;
  summary.episodes.resize(specs.size());
  int done = 0;
  run_episodes(
      specs.size(), options.jobs,
      [&](std::size_t i, const ExecutionContext& ctx) { summary.episodes[i] = run_coat_check_episode(specs[i], ctx); },
      [&](std::size_t i) {
        if (on_episode) on_episode(++done, summary.episodes[i]);
      });
  for (const CoatCheckEpisodeResult& e : summary.episodes)
    count_episode(summary, e.stages, e.success(), e.engine_rim_held, e.truth_rim_held);
  summary.detection = detection_quality(summary.episodes);
  time_run(summary, summary.episodes, start);
  return summary;
}

}  // namespace weft::harness
