// `weft bench HOTPATH|all [--json FILE] [--repetitions N]`: the Google Benchmark suites, then the ratios.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/harness/bench/bench_results.hpp"
#include "weft/harness/bench/cpu_affinity.hpp"
#include "weft/harness/bench/instructions.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::cli {
namespace {

struct BenchArgs {
  std::string hot_path = "all";
  std::string filter;
  std::string summarize;
  std::string cpus;
  std::string chart;
  bool instructions = false;
  harness::BenchOptions options;
};

// weft_benchmarks, built next to this executable: the child that callgrind runs.
std::string benchmarks_binary() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return (self.parent_path() / "weft_benchmarks").string();
}

int run_instruction_counts(const BenchArgs& args) {
  const auto counts = harness::count_instructions(args.options.filter, benchmarks_binary());
  std::printf("%s", harness::format_instruction_counts(counts).c_str());
  if (!args.options.json_path.empty()) {
    std::ofstream file(args.options.json_path);
    file << harness::instruction_counts_json(counts);
    require(file.good(), ErrorCode::bad_file, args.options.json_path + ": cannot write");
  }
  return exit_ok;
}

// The ratio table of a run, and its speed-up chart when one was asked for.
int report(const std::string& json_path, const std::string& chart) {
  const auto runs = harness::read_benchmark_json(json_path);
  std::printf("%s", harness::summarize_benchmarks(runs).c_str());
  if (!chart.empty()) {
    harness::write_speedup_chart(harness::speedups(runs), chart);
    std::printf("speed-up chart: %s\n", chart.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_bench_command(CLI::App& weft) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* app = weft.add_subcommand("bench", "Run the Google Benchmark suites and print speed-up ratios");
  app->add_option("hot_path", args->hot_path, "Hot path to benchmark, or all")->capture_default_str();
  app->add_option("--json", args->options.json_path, "Write Google Benchmark's JSON here");
  app->add_option("--repetitions", args->options.repetitions, "Repetitions of each benchmark (medians need ≥ 3)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--min-time", args->options.min_time_s, "Minimum seconds per repetition")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--filter", args->filter, "Regex on benchmark names, within the hot path");
  app->add_option("--summarize", args->summarize, "Print the ratio table of an existing JSON file and exit");
  app->add_option("--chart", args->chart, "Also draw the speed-ups as a PNG chart (gnuplot) here");
  app->add_option("--cpus", args->cpus, "Pin every thread to these CPUs, e.g. 0,1 or 0-3");
  app->add_flag("--instructions", args->instructions,
                "Count instructions per iteration under callgrind instead of timing (noise-free)");
  return with_trace_option({app, [args] {
                              if (!args->summarize.empty()) return report(args->summarize, args->chart);
                              const std::string prefix =
                                  args->hot_path == "all"
                                      ? ""
                                      : std::string(to_string(parse_hot_path(args->hot_path))) + "/";
                              args->options.filter = "^" + prefix + (args->filter.empty() ? ".*" : ".*" + args->filter);
                              if (!args->cpus.empty()) args->options.cpus = harness::parse_cpu_list(args->cpus);
                              if (args->instructions) return run_instruction_counts(*args);
                              std::string json_path = args->options.json_path;
                              if (json_path.empty()) args->options.json_path = json_path = "/tmp/weft-bench-last.json";
                              const int code = harness::run_benchmarks(args->options);
                              if (code != 0) return code;
                              std::printf("\n");
                              return report(json_path, args->chart);
                            }});
}

}  // namespace weft::cli
