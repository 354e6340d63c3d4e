// `weft bench HOTPATH|all [--json FILE] [--repetitions N]`: the Google Benchmark suites, then the ratios.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "weft/harness/bench.hpp"
#include "weft/harness/bench_results.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::cli {
namespace {

struct BenchArgs {
  std::string hot_path = "all";
  std::string filter;
  std::string summarize;
  harness::BenchOptions options;
};

}  // namespace

Command add_bench_command(CLI::App& weft) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* app = weft.add_subcommand("bench", "Run the Google Benchmark suites and print speed-up ratios");
  app->add_option("hot_path", args->hot_path, "Hot path to benchmark, or all")->capture_default_str();
  app->add_option("--json", args->options.json_path, "Write Google Benchmark's JSON here");
  app->add_option("--repetitions", args->options.repetitions, "Repetitions of each benchmark (medians need ≥ 3)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--min-time", args->options.min_time_s, "Minimum seconds per repetition")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--filter", args->filter, "Regex on benchmark names, within the hot path");
  app->add_option("--summarize", args->summarize, "Print the ratio table of an existing JSON file and exit");
  return {app, [args] {
            if (!args->summarize.empty()) {
              std::printf("%s", harness::summarize_benchmarks(harness::read_benchmark_json(args->summarize)).c_str());
              return exit_ok;
            }
            const std::string prefix = args->hot_path == "all" ? "" : std::string(to_string(parse_hot_path(args->hot_path))) + "/";
            args->options.filter = "^" + prefix + (args->filter.empty() ? ".*" : ".*" + args->filter);
            std::string json_path = args->options.json_path;
            if (json_path.empty()) args->options.json_path = json_path = "/tmp/weft-bench-last.json";
            const int code = harness::run_benchmarks(args->options);
            if (code != 0) return code;
            std::printf("\n%s", harness::summarize_benchmarks(harness::read_benchmark_json(json_path)).c_str());
            return exit_ok;
          }};
}

}  // namespace weft::cli
