// `weft compare BASE.json NEW.json [--threshold 5%] [--alpha 0.05] [--json]`: did the new run get slower?
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/trace.hpp"
#include "weft/harness/bench/bench_results.hpp"
#include "weft/harness/bench/compare.hpp"

namespace weft::cli {
namespace {

struct CompareArgs {
  std::string base;
  std::string next;
  std::string threshold = "5%";
  harness::CompareOptions options;
  bool json = false;
  std::string chart;
};

int run_compare(const CompareArgs& args) {
  harness::CompareOptions options = args.options;
  options.threshold = harness::parse_threshold(args.threshold);
  const trace::Scope scope("compare", "cli");
  const harness::Comparison comparison = harness::compare_benchmarks(harness::read_benchmark_json(args.base),
                                                                     harness::read_benchmark_json(args.next), options);
  const std::string report =
      args.json ? harness::comparison_json(comparison, options) : harness::format_comparison(comparison, options);
  std::printf("%s", report.c_str());
  if (!args.chart.empty()) harness::write_comparison_chart(comparison, options, args.chart);
  return comparison.regressed() ? exit_failed : exit_ok;
}

}  // namespace

Command add_compare_command(CLI::App& weft) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* app = weft.add_subcommand(
      "compare", "Compare two Google Benchmark JSON runs; exit 1 on a significant slowdown beyond the threshold");
  app->add_option("base", args->base, "Baseline JSON (weft bench --json, or any Google Benchmark binary's)")
      ->required();
  app->add_option("new", args->next, "New JSON to judge against the baseline")->required();
  app->add_option("--threshold", args->threshold, "Slowdown of the median that fails the run, e.g. 5%")
      ->capture_default_str();
  app->add_option("--alpha", args->options.alpha, "Significance level of the two-sided Mann-Whitney U test")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--min-repetitions", args->options.min_repetitions,
                  "Fewer repetitions than this on a side: show the change but claim no significance")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_flag("--json", args->json, "Print the comparison as JSON");
  app->add_option("--chart", args->chart, "Also draw each median's change as a PNG chart (gnuplot) here");
  return with_trace_option({app, [args] { return run_compare(*args); }});
}

}  // namespace weft::cli
