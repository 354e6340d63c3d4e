// What every task of `weft trials` tallies: episodes and successes, each stage's reached and passed, the
// failures by reason, and where the engine's own check and hw_emul's truth disagreed; Wilson intervals.
#pragma once

#include <array>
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
};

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
