// Scheduling, running and tallying trials (trial_run.hpp).
#include "weft/harness/trials/trial_run.hpp"

#include <chrono>
#include <cstdio>

#include "weft/core/error.hpp"
#include "weft/harness/trials/parallel_episodes.hpp"

namespace weft::harness {
namespace {

void validate(const TrialOptions& o) {
  require(o.task == "fold-from-pile", ErrorCode::invalid_argument,
          "unknown task '" + o.task + "' (weft trials runs: fold-from-pile, coat-check)");
  require_run_options(o);
  require(!o.types.empty(), ErrorCode::invalid_argument, "--types names no garment type");
  for (hw_emul::GarmentType t : o.types) {
    require(t != hw_emul::GarmentType::cap, ErrorCode::invalid_argument, "--types: a cap is not folded");
  }
}

void tally(TrialSummary& s, const FoldEpisodeResult& e) {
  const std::string type(hw_emul::to_string(e.spec.type));
  const bool success = e.verdict.success();
  count_episode(s, e.verdict.stages, success, e.verdict.engine_folded, e.verdict.truth_folded);
  Tally& t = s.by_type[type];
  ++t.trials, t.successes += success ? 1 : 0;
  for (const engine::StageVerdict& v : e.verdict.stages) {
    Tally& st = s.stages_by_type[type][v.stage];
    ++st.trials, st.successes += v.passed ? 1 : 0;
  }
}

}  // namespace

void require_run_options(const TrialOptions& o) {
  require(o.trials >= 1, ErrorCode::invalid_argument, "--trials must be at least 1");
  require(o.fault_rate >= 0 && o.fault_rate <= 1, ErrorCode::invalid_argument, "--faults must be in [0, 1]");
  require(o.jobs >= 0, ErrorCode::invalid_argument, "--jobs must not be negative");
}

std::vector<std::string> trial_tasks() { return {"fold-from-pile", "coat-check"}; }

std::vector<FoldEpisodeSpec> schedule_episodes(const TrialOptions& options) {
  validate(options);
  std::vector<FoldEpisodeSpec> specs(static_cast<std::size_t>(options.trials));
  for (int i = 0; i < options.trials; ++i) {
    FoldEpisodeSpec& s = specs[static_cast<std::size_t>(i)];
    s.type = options.types[static_cast<std::size_t>(i) % options.types.size()];
    s.seed = episode_seed(options.seed, i);
    s.fault_rate = options.fault_rate;
    s.vertex_spacing_m = options.vertex_spacing_m;
  }
  return specs;
}

TrialSummary run_trials(const TrialOptions& options,
                        const std::function<void(int done, const FoldEpisodeResult&)>& on_episode) {
  const std::vector<FoldEpisodeSpec> specs = schedule_episodes(options);
  const auto start = std::chrono::steady_clock::now();
  KnowledgeOptions knowing;
  knowing.instances_per_class = options.train_instances;
  const TrainedKnowledge knowledge = cached_knowledge(
      knowing, options.cache_dir, [](const std::string& what) { std::fprintf(stderr, "%s\n", what.c_str()); });
  TrialSummary summary;
  summary.options = options;
  summary.episodes.resize(specs.size());
  int done = 0;
  run_episodes(
      specs.size(), options.jobs,
      [&](std::size_t i, const ExecutionContext& ctx) {
        summary.episodes[i] = run_fold_episode(specs[i], knowledge, ctx);
      },
      [&](std::size_t i) {
        if (on_episode) on_episode(++done, summary.episodes[i]);
      });
  for (const FoldEpisodeResult& e : summary.episodes) tally(summary, e);
  time_run(summary, summary.episodes, start);
  return summary;
}

}  // namespace weft::harness
