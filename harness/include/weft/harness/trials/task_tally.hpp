// What every task of `weft trials` tallies: episodes and successes, each stage's reached and passed, the
// failures by reason, and where the engine's own check and hw_emul's truth disagreed; Wilson intervals.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "weft/engine/tasks/task_log.hpp"

namespace weft::harness {

struct Tally {
  int successes = 0;
  int trials = 0;
};

struct TaskTally {
  Tally total;
  std::map<std::string, Tally> stages;                         // per stage: episodes that reached it, and passed it
  std::map<std::string, std::map<std::string, int>> failures;  // stage → reason (numbers as #) → episodes
  int engine_only = 0;                                         // the engine said it succeeded, truth did not
  int truth_only = 0;                                          // truth saw it succeed, the engine did not
  double robot_s_mean = 0;
  double perception_share = 0;     // perception wall time over simulated robot time, all episodes together
  double wall_s = 0;               // the whole run (fold-from-pile's: the forest's training included)
  double episode_wall_s_mean = 0;  // one episode on one core
};

// Sets the time figures from the episodes (each with robot_s, perception_s and wall_s) and the run's start.
template <class Episode>
void time_run(TaskTally& tally, const std::vector<Episode>& episodes, std::chrono::steady_clock::time_point start) {
  double robot_s = 0, perception_s = 0, wall_s = 0;
  for (const Episode& e : episodes) robot_s += e.robot_s, perception_s += e.perception_s, wall_s += e.wall_s;
  const double n = static_cast<double>(std::max<std::size_t>(1, episodes.size()));
  tally.robot_s_mean = robot_s / n;
  tally.perception_share = robot_s > 0 ? perception_s / robot_s : 0;
  tally.episode_wall_s_mean = wall_s / n;
  tally.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Counts one episode: its stages as reached (passed or failed with a reason), whether it succeeded, and
// whether the engine's verdict on the whole task and truth's disagree.
void count_episode(TaskTally& tally, const std::vector<engine::StageVerdict>& stages, bool success, bool engine_says,
                   bool truth_says);

// The Wilson score interval at 95 % for `successes` of `trials` (0 trials give [0, 1]).
std::array<double, 2> wilson95(int successes, int trials);

// "k/n  rate %  [lo, hi] %", the tables' column.
std::string rate_text(const Tally& t);

// The tables' failure lines: "failures (stage: reason, numbers as #):" and one "  stage: reason  ×n" each.
std::string failures_text(const TaskTally& tally);

// A reason with its numbers replaced by '#', so that reasons of one kind are counted together.
std::string reason_kind(const std::string& reason);

}  // namespace weft::harness
