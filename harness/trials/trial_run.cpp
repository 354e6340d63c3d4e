// Scheduling, running and tallying trials (trial_run.hpp).
#include "weft/harness/trials/trial_run.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

// The forest's procedural training garments and the templates' database garments come from these seeds;
// an episode's garments come from splitmix64 of (trial seed, episode), so they are disjoint by seed.

std::uint64_t episode_seed(std::uint64_t seed, int episode) {
  std::uint64_t z = seed * 0x100000001b3ull + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(episode + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void validate(const TrialOptions& o) {
  require(o.task == "fold-from-pile", ErrorCode::invalid_argument,
          "unknown task '" + o.task + "' (weft trials runs: fold-from-pile)");
  require(o.trials >= 1, ErrorCode::invalid_argument, "--trials must be at least 1");
  require(!o.types.empty(), ErrorCode::invalid_argument, "--types names no garment type");
  for (hw_emul::GarmentType t : o.types) {
    require(t != hw_emul::GarmentType::cap, ErrorCode::invalid_argument, "--types: a cap is not folded");
  }
  require(o.fault_rate >= 0 && o.fault_rate <= 1, ErrorCode::invalid_argument, "--faults must be in [0, 1]");
  require(o.jobs >= 0, ErrorCode::invalid_argument, "--jobs must not be negative");
}

void tally(TrialSummary& s, const FoldEpisodeResult& e) {
  const std::string type(hw_emul::to_string(e.spec.type));
  const bool success = e.verdict.success();
  for (Tally* t : {&s.total, &s.by_type[type]}) ++t->trials, t->successes += success ? 1 : 0;
  for (const engine::StageVerdict& v : e.verdict.stages) {
    for (Tally* t : {&s.stages[v.stage], &s.stages_by_type[type][v.stage]})
      ++t->trials, t->successes += v.passed ? 1 : 0;
    if (!v.passed) ++s.failures[v.stage][reason_kind(v.reason)];
  }
  if (e.verdict.engine_folded && !e.verdict.truth_folded) ++s.engine_only;
  if (e.verdict.truth_folded && !e.verdict.engine_folded) ++s.truth_only;
}

}  // namespace

std::vector<std::string> trial_tasks() { return {"fold-from-pile"}; }

std::array<double, 2> wilson95(int successes, int trials) {
  if (trials <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054, n = trials, p = successes / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string reason_kind(const std::string& reason) {
  std::string kind;
  for (std::size_t i = 0; i < reason.size();) {
    const bool digit = std::isdigit(static_cast<unsigned char>(reason[i])) != 0;
    if (!digit) {
      kind += reason[i++];
      continue;
    }
    while (i < reason.size() && (std::isdigit(static_cast<unsigned char>(reason[i])) || reason[i] == '.')) ++i;
    kind += '#';
  }
  return kind;
}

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
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::min(options.jobs > 0 ? options.jobs : cores, options.trials);
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  int done = 0;
  std::exception_ptr failure;
  const auto worker = [&] {
    omp_set_num_threads(1);  // hw_emul's renderer: one core per episode, the episodes fill the machine
    ExecutionContext ctx = ExecutionContext::from_environment();
    ctx.threads = 1;
    for (std::size_t i; (i = next++) < specs.size();) {
      try {
        FoldEpisodeResult result = run_fold_episode(specs[i], knowledge, ctx);
        const std::lock_guard<std::mutex> held(lock);
        summary.episodes[i] = std::move(result);
        if (on_episode) on_episode(++done, summary.episodes[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> held(lock);
        if (!failure) failure = std::current_exception();
        next = specs.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  double robot_s = 0, perception_s = 0;
  for (const FoldEpisodeResult& e : summary.episodes) {
    tally(summary, e);
    robot_s += e.robot_s, perception_s += e.perception_s;
    summary.episode_wall_s_mean += e.wall_s / static_cast<double>(specs.size());
  }
  summary.robot_s_mean = robot_s / static_cast<double>(specs.size());
  summary.perception_share = robot_s > 0 ? perception_s / robot_s : 0;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace weft::harness
