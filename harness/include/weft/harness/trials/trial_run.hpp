// `weft trials`: many independent episodes of a task on hw_emul, run in parallel (parallel_episodes.hpp),
// tallied by stage, failure reason and, for fold-from-pile, garment type.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "weft/harness/robot/garment_knowledge.hpp"
#include "weft/harness/trials/fold_episode.hpp"
#include "weft/harness/trials/task_tally.hpp"

namespace weft::harness {

struct TrialOptions {
  std::string task = "fold-from-pile";
  int trials = 6;
  std::uint64_t seed = 1;
  // fold-from-pile's garments, scheduled round-robin, so each gets trials / types.size() episodes (the first ones one
  // more).
  std::vector<hw_emul::GarmentType> types{hw_emul::GarmentType::towel, hw_emul::GarmentType::shorts,
                                          hw_emul::GarmentType::tshirt};
  double fault_rate = 0;
  float vertex_spacing_m = 0.02f;
  int jobs = 0;                                                  // episodes at once; 0: one per core
  int train_instances = KnowledgeOptions{}.instances_per_class;  // the forest's garments per class
  std::string cache_dir = default_knowledge_cache();             // where the trained forest is kept
};

// fold-from-pile's tally; engine_only: the engine said folded, truth did not (truth_only the other way).
struct TrialSummary : TaskTally {
  TrialOptions options;
  std::vector<FoldEpisodeResult> episodes;  // in schedule order
  std::map<std::string, Tally> by_type;
  std::map<std::string, std::map<std::string, Tally>> stages_by_type;
};

// What every task's run requires of its options: at least one trial, a fault rate in [0, 1], jobs ≥ 0.
// Throws weft::Error(invalid_argument) naming the option.
void require_run_options(const TrialOptions& options);

std::vector<std::string> trial_tasks();  // the tasks `weft trials` runs

// The episode specs of a run, in schedule order.
std::vector<FoldEpisodeSpec> schedule_episodes(const TrialOptions& options);

// Throws weft::Error for a task other than fold-from-pile, no trials, no types, a cap (not folded) or a rate outside
// [0, 1]. `on_episode` (may be empty) is called, under a lock, as each episode ends.
TrialSummary run_trials(const TrialOptions& options,
                        const std::function<void(int done, const FoldEpisodeResult&)>& on_episode = {});

}  // namespace weft::harness
