// `weft trials --task fold-from-pile|coat-check --trials N --seed S [--types a,b] [--faults RATE] [--json F]
// [--chart F]`: many independent episodes of a paper's task on hw_emul, with the paper's success table beside
// ours (seed 002's Table III, seed 004's Table I). Exits 0 when the trials ran, whatever their outcomes.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/common/progress.hpp"
#include "weft/harness/trials/coat_check_report.hpp"
#include "weft/harness/trials/trial_report.hpp"

namespace weft::cli {
namespace {

struct TrialsArgs {
  harness::TrialOptions options;
  std::vector<std::string> types{"towel", "shorts", "tshirt"};
  std::string json_path;
  std::string chart_path;
};

void write_json(const std::string& path, const std::string& json) {
  std::ofstream file(path);
  file << json;
  require(file.good(), ErrorCode::bad_file, path + ": cannot write");
  std::printf("json: %s\n", path.c_str());
}

// Seed 004 §V-B: no forest to train, no garment types, no chart.
int run_coat_check(const TrialsArgs& args) {
  require(args.chart_path.empty(), ErrorCode::invalid_argument, "--chart: coat-check has no per-type chart");
  harness::schedule_coat_check(args.options);
  harness::Progress progress("trials: coat-check", static_cast<std::size_t>(args.options.trials));
  const harness::CoatCheckSummary summary =
      harness::run_coat_check_trials(args.options, [&](int done, const harness::CoatCheckEpisodeResult& e) {
        progress.update(static_cast<std::size_t>(done), e.summary().substr(0, 70));
      });
  std::printf("%s", harness::coat_check_table(summary).c_str());
  if (!args.json_path.empty()) write_json(args.json_path, harness::coat_check_json(summary));
  return exit_ok;
}

int run_trials(TrialsArgs args) {
  if (args.options.task == "coat-check") return run_coat_check(args);
  args.options.types.clear();
  for (const std::string& t : args.types) args.options.types.push_back(hw_emul::parse_garment_type(t));
  harness::schedule_episodes(args.options);  // bad options fail before the forest is trained
  harness::Progress progress("trials: " + args.options.task, static_cast<std::size_t>(args.options.trials));
  progress.update(0, "training the forest");
  const harness::TrialSummary summary =
      harness::run_trials(args.options, [&](int done, const harness::FoldEpisodeResult& e) {
        progress.update(static_cast<std::size_t>(done),
                        std::string(hw_emul::to_string(e.spec.type)) + ": " + e.verdict.summary().substr(0, 60));
      });
  std::printf("%s", harness::trials_table(summary).c_str());
  if (!args.json_path.empty()) write_json(args.json_path, harness::trials_json(summary));
  if (!args.chart_path.empty()) {
    harness::write_trials_chart(summary, args.chart_path);
    std::printf("chart: %s\n", args.chart_path.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_trials_command(CLI::App& weft) {
  auto args = std::make_shared<TrialsArgs>();
  CLI::App* app = weft.add_subcommand(
      "trials", "Run many independent episodes of a paper's task on hw_emul and tally them against the paper");
  app->add_option("--task", args->options.task, "The task: fold-from-pile (seed 002) or coat-check (seed 004 §V-B)")
      ->capture_default_str();
  app->add_option("--trials", args->options.trials, "Episodes to run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--seed", args->options.seed, "Seed of every episode's random choices")->capture_default_str();
  app->add_option("--types", args->types, "Garment types, scheduled round-robin (towel, shorts, tshirt, shirt, ...)")
      ->delimiter(',')
      ->capture_default_str();
  app->add_option("--faults", args->options.fault_rate,
                  "Probability of a dropped frame, grasp slip and IK failure per event")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--spacing", args->options.vertex_spacing_m, "Garment mesh vertex spacing in metres")
      ->check(CLI::Range(0.01, 0.06))
      ->capture_default_str();
  app->add_option("--cache", args->options.cache_dir, "Folder of the cached trained forest")->capture_default_str();
  app->add_option("--train-instances", args->options.train_instances,
                  "Training garments per forest class (fewer trains faster and recognises worse)")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  app->add_option("--jobs", args->options.jobs, "Episodes at once (0: one per core); the tally does not depend on it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--json", args->json_path, "Write the tally and every episode's verdict as JSON here");
  app->add_option("--chart", args->chart_path, "Write the per-type success chart (PNG, gnuplot) here");
  return with_trace_option({app, [args] { return run_trials(*args); }});
}

}  // namespace weft::cli
