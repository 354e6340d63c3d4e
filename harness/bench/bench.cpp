// Running the suites: weft's options become Google Benchmark flags, and the machine goes into the context.
#include "weft/harness/bench/bench.hpp"

#include <benchmark/benchmark.h>

#include <opencv2/core/version.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "progress_reporter.hpp"
#include "weft/harness/bench/cpu_affinity.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {

void register_benchmarks() {
  static bool registered = false;
  if (registered) return;
  registered = true;
#define WEFT_HOT_PATH(name, strict_fp) register_##name##_benchmarks();
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
  register_pile_pickup_benchmarks();
  register_boundary_benchmarks();
  register_hw_emul_benchmarks();
}

void add_benchmark_context() {
  benchmark::AddCustomContext("weft_compiler", "g++ " __VERSION__);
  benchmark::AddCustomContext("weft_opencv", CV_VERSION);
  for (const BackendStatus& s : backend_table()) {
    if (s.hot_path != HotPath::integral) continue;  // the same device and target serve every hot path
    benchmark::AddCustomContext("weft_backend_" + std::string(to_string(s.backend)),
                                (s.usable ? "" : "unusable: ") + s.detail);
  }
}

namespace {

void initialize(std::vector<std::string> flags) {
  std::vector<char*> argv;
  for (std::string& f : flags) argv.push_back(f.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
}

}  // namespace

std::vector<std::string> list_benchmarks(const std::string& filter) {
  register_benchmarks();
  initialize({"weft-bench", "--benchmark_list_tests=true", "--benchmark_filter=" + filter});
  std::ostringstream listing;
  benchmark::ConsoleReporter lister;
  lister.SetOutputStream(&listing);
  lister.SetErrorStream(&listing);
  benchmark::RunSpecifiedBenchmarks(&lister);
  std::vector<std::string> names;
  std::istringstream lines(listing.str());
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

int run_benchmarks(const BenchOptions& options) {
  if (!options.cpus.empty()) pin_to_cpus(options.cpus);  // first: before any runtime starts its threads
  const std::size_t runs = list_benchmarks(options.filter).size() * static_cast<std::size_t>(options.repetitions);
  add_benchmark_context();
  benchmark::AddCustomContext("weft_cpus", current_cpus());
  std::vector<std::string> flags{"weft-bench",
                                 "--benchmark_list_tests=false",
                                 "--benchmark_filter=" + options.filter,
                                 "--benchmark_repetitions=" + std::to_string(options.repetitions),
                                 "--benchmark_min_time=" + std::to_string(options.min_time_s),
                                 "--benchmark_report_aggregates_only=false"};
  if (!options.json_path.empty()) {
    flags.push_back("--benchmark_out=" + options.json_path);
    flags.push_back("--benchmark_out_format=json");
  }
  flags.insert(flags.end(), options.extra_flags.begin(), options.extra_flags.end());

  std::vector<char*> argv;
  for (std::string& f : flags) argv.push_back(f.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (benchmark::ReportUnrecognizedArguments(argc, argv.data())) return 2;
  ProgressReporter reporter(runs);
  const std::size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return ran > 0 ? 0 : 2;
}

}  // namespace weft::harness
