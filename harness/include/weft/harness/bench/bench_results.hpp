// Reading Google Benchmark JSON (weft's or any plain Google Benchmark binary's) and summarising it as the
// ratios bench_results/ records: each backend against the reference and the peer measured in the same run.
#pragma once

#include <map>
#include <optional>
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
  std::string who;    // a backend (reference, simd, opencl) or a peer (opencv, pcl-fpfh, ...)
  std::string shape;  // everything between `who` and threads: size and variants
  int threads = 1;
  bool valid = false;
};
BenchmarkName parse_benchmark_name(const std::string& name);

// One fast backend's benchmark set against the reference (same hot path and shape, any thread count: the
// reference is single-threaded by definition) and against each peer at the same shape and thread count.
struct Speedup {
  std::string name;
  BenchmarkName parts;
  double median_ms = 0;
  std::optional<double> over_reference;      // reference median / this median
  std::map<std::string, double> over_peers;  // peer -> peer median / this median
};
std::vector<Speedup> speedups(const std::vector<BenchmarkSamples>& runs);

// A Markdown table: per benchmark, the median, the spread, and the speed-up over the reference (same shape)
// and over every peer measured at the same shape and thread count.
std::string summarize_benchmarks(const std::vector<BenchmarkSamples>& runs);

// A bar chart (log scale) of every speed-up in `speedups`: over the reference and over each peer, one bar
// group per fast benchmark. weft::Error(invalid_argument) when there is no ratio to draw.
void write_speedup_chart(const std::vector<Speedup>& speedups, const std::string& png_path);

}  // namespace weft::harness
