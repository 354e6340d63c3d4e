// weft_benchmarks: every suite behind Google Benchmark's own command line, for users of its tools.
#include <benchmark/benchmark.h>

#include "weft/harness/bench/bench.hpp"

int main(int argc, char** argv) {
  weft::harness::register_benchmarks();
  weft::harness::add_benchmark_context();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
