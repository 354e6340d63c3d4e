// `weft robot [--scene pile-3] [--seed S] [--faults RATE] [--json F] [--chart F.png] [--trace F]`: the
// simulated robot loop for one garment from a pile, with its latency report and verdict; exits 1 when the
// garment was not folded.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/robot/robot_run.hpp"

namespace weft::cli {
namespace {

struct RobotArgs {
  harness::RobotOptions options;
  std::string json_path;
  std::string chart_path;  // default: the JSON path with .png
};

int run_robot(const RobotArgs& args) {
  const harness::RobotRun run = harness::run_robot(args.options);
  std::printf("%s", harness::format_loop_table(run.report).c_str());
  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    file << run.json;
    require(file.good(), ErrorCode::bad_file, args.json_path + ": cannot write");
  }
  std::string chart = args.chart_path;
  if (chart.empty() && !args.json_path.empty()) chart = std::filesystem::path(args.json_path).replace_extension(".png");
  if (!chart.empty()) {
    harness::write_loop_chart(run.report, chart);
    std::printf("chart: %s\n", chart.c_str());
  }
  std::printf("%s\n", run.folded ? "folded" : "not folded (exit 1): the verdict above names the stage that failed");
  return run.folded ? exit_ok : exit_failed;
}

}  // namespace

Command add_robot_command(CLI::App& weft) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* app =
      weft.add_subcommand("robot", "Run the simulated robot loop for one garment from a pile, with its latency report");
  app->add_option("--scene", args->options.scene, "pile-1 … pile-5: that many garments dropped into a pile")
      ->capture_default_str();
  app->add_option("--seed", args->options.seed, "Seed of the pile, sensor noise and faults")->capture_default_str();
  app->add_option("--faults", args->options.fault_rate,
                  "Probability of a dropped frame, grasp slip and IK failure per event")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--spacing", args->options.vertex_spacing_m,
                  "Garment mesh vertex spacing in metres (coarser is faster)")
      ->check(CLI::Range(0.01, 0.06))
      ->capture_default_str();
  app->add_option("--cache", args->options.cache_dir, "Folder of the cached trained forest")->capture_default_str();
  app->add_option("--train-instances", args->options.train_instances,
                  "Training garments per forest class (fewer trains faster and recognises worse)")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  app->add_option("--json", args->json_path, "Write the report as JSON here (and the chart next to it as .png)");
  app->add_option("--chart", args->chart_path, "Write the budget-vs-measured chart (PNG, gnuplot) here");
  return with_trace_option({app, [args] { return run_robot(*args); }});
}

}  // namespace weft::cli
