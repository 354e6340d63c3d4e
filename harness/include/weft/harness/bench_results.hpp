// Reading Google Benchmark JSON (weft's or any plain Google Benchmark binary's) and summarising it as the
// ratios bench_results/ records: each backend against the reference and the peer measured in the same run.
#pragma once

#include <string>
#include <vector>

namespace weft::harness {

// All repetitions of one benchmark, in milliseconds of real time.
struct BenchmarkSamples {
  std::string name;
  std::vector<double> real_time_ms;
  double median_ms() const;
};

// Throws weft::Error(bad_file) for a missing or malformed file.
std::vector<BenchmarkSamples> read_benchmark_json(const std::string& path);

// The parts of a weft benchmark name: hotpath/who/WxH[/variant...]/threads:N.
struct BenchmarkName {
  std::string hot_path;
  std::string who;       // a backend (reference, simd, opencl) or a peer (opencv, pcl-fpfh, ...)
  std::string shape;     // everything between `who` and threads: size and variants
  int threads = 1;
  bool valid = false;
};
BenchmarkName parse_benchmark_name(const std::string& name);

// A Markdown table: per benchmark, the median, the spread, and the speed-up over the reference (same shape)
// and over every peer measured at the same shape and thread count.
std::string summarize_benchmarks(const std::vector<BenchmarkSamples>& runs);

}  // namespace weft::harness
