// `weft trials`: many independent episodes of a task on hw_emul, run in parallel, tallied by stage, garment
// type and failure reason. Episode i's every random choice comes from (seed, i), and each episode runs on
// one thread, so the tally does not depend on how many run at once.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "weft/harness/robot/garment_knowledge.hpp"
#include "weft/harness/trials/fold_episode.hpp"

namespace weft::harness {

struct TrialOptions {
  std::string task = "fold-from-pile";
  int trials = 6;
  std::uint64_t seed = 1;
  // Scheduled round-robin, so each gets trials / types.size() episodes (the first ones one more).
  std::vector<hw_emul::GarmentType> types{hw_emul::GarmentType::towel, hw_emul::GarmentType::shorts,
                                          hw_emul::GarmentType::tshirt};
  double fault_rate = 0;
  float vertex_spacing_m = 0.02f;
  int jobs = 0;                                                  // episodes at once; 0: one per core
  int train_instances = KnowledgeOptions{}.instances_per_class;  // the forest's garments per class
  std::string cache_dir = default_knowledge_cache();             // where the trained forest is kept
};

struct Tally {
  int successes = 0;
  int trials = 0;
};

struct TrialSummary {
  TrialOptions options;
  std::vector<FoldEpisodeResult> episodes;  // in schedule order
  Tally total;
  std::map<std::string, Tally> stages;  // per stage: episodes that reached it, and those that passed it
  std::map<std::string, Tally> by_type;
  std::map<std::string, std::map<std::string, Tally>> stages_by_type;
  std::map<std::string, std::map<std::string, int>> failures;  // stage → reason (numbers as #) → episodes
  int engine_only = 0;                                         // the engine said folded, truth did not
  int truth_only = 0;                                          // truth saw it folded, the engine did not
  double robot_s_mean = 0;
  double perception_share = 0;     // perception wall time over simulated robot time, all episodes together
  double wall_s = 0;               // the whole run, the forest's training included
  double episode_wall_s_mean = 0;  // one episode on one core
};

std::vector<std::string> trial_tasks();  // the tasks `weft trials` runs

// The Wilson score interval at 95 % for `successes` of `trials` (0 trials give [0, 1]).
std::array<double, 2> wilson95(int successes, int trials);

// A reason with its numbers replaced by '#', so that reasons of one kind are counted together.
std::string reason_kind(const std::string& reason);

// The episode specs of a run, in schedule order.
std::vector<FoldEpisodeSpec> schedule_episodes(const TrialOptions& options);

// Throws weft::Error for an unknown task, no trials, no types, a cap (not folded) or a rate outside [0, 1].
// `on_episode` (may be empty) is called, under a lock, as each episode ends.
TrialSummary run_trials(const TrialOptions& options,
                        const std::function<void(int done, const FoldEpisodeResult&)>& on_episode = {});

}  // namespace weft::harness
