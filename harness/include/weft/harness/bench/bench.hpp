// Google Benchmark suites of every hot path, named hotpath/backend-or-peer/WxH[/variant]/threads:N.
#pragma once

#include <string>
#include <vector>

namespace weft::harness {

// Registers every suite with Google Benchmark (explicitly, so a static library's suites are never dropped
// by the linker). Safe to call once per process.
void register_benchmarks();
// Per hot path of hot_paths.def: register_<name>_benchmarks (bench/<name>_bench.cpp), names "<name>/...".
#define WEFT_HOT_PATH(name, strict_fp) void register_##name##_benchmarks();
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
// FINDDD's PCA and PCL peers (register_finddd_benchmarks calls them), and the suites that are no hot path.
void register_finddd_pca_benchmarks();
void register_finddd_peer_benchmarks();
void register_pile_pickup_benchmarks();
void register_boundary_benchmarks();
void register_hw_emul_benchmarks();

// Records the machine and library versions in the benchmark JSON's "context" (bench_results/ relies on it).
void add_benchmark_context();

// Runs the registered benchmarks whose names match `filter` (a regex), with Google Benchmark's own flags
// after weft's; returns the process exit code.
struct BenchOptions {
  std::string filter = ".*";
  std::string json_path;  // empty: no JSON file
  int repetitions = 5;
  double min_time_s = 0.2;
  std::vector<int> cpus;                 // empty: not pinned; else every thread runs on these CPUs (cpu_affinity.hpp)
  std::vector<std::string> extra_flags;  // passed to Google Benchmark verbatim
};
int run_benchmarks(const BenchOptions& options);

// The names of the registered benchmarks that match `filter`, in the order they would run.
std::vector<std::string> list_benchmarks(const std::string& filter);

}  // namespace weft::harness
