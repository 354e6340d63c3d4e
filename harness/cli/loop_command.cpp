// `weft loop [--scene NAME] [--seed S] [--json F] [--chart F.png] [--trace F]`: every perception stage that
// exists, on real or generated frames, against the latency budgets of the papers.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/loop/perception_loop.hpp"

namespace weft::cli {
namespace {

struct LoopArgs {
  harness::LoopOptions options;
  std::string json_path;
  std::string chart_path;  // default: the JSON path with .png
};

int run_loop(const LoopArgs& args) {
  const harness::LoopReport report = harness::run_loop(args.options);
  std::printf("%s", harness::format_loop_table(report).c_str());
  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    file << harness::loop_json(report);
    require(file.good(), ErrorCode::bad_file, args.json_path + ": cannot write");
  }
  std::string chart = args.chart_path;
  if (chart.empty() && !args.json_path.empty()) chart = std::filesystem::path(args.json_path).replace_extension(".png");
  if (!chart.empty()) {
    harness::write_loop_chart(report, chart);
    std::printf("chart: %s\n", chart.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_loop_command(CLI::App& weft) {
  auto args = std::make_shared<LoopArgs>();
  CLI::App* app =
      weft.add_subcommand("loop", "Run every existing perception stage on a scene against its latency budget");
  app->add_option("--scene", args->options.scene, "clopema, tum, synthetic, or an hw_emul scene (weft scene --list)")
      ->capture_default_str();
  app->add_option("--seed", args->options.seed, "Seed of the synthetic scene's frames")->capture_default_str();
  app->add_option("--repeats", args->options.repeats, "Runs of each stage on each frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--json", args->json_path, "Write the report as JSON here (and the chart next to it as .png)");
  app->add_option("--chart", args->chart_path, "Write the budget-vs-measured chart (PNG, gnuplot) here");
  return with_trace_option({app, [args] { return run_loop(*args); }});
}

}  // namespace weft::cli
