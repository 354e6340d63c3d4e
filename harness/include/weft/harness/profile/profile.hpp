// `weft profile HOTPATH`: one hot path in a steady loop on realistic input, long enough for perf, callgrind or
// heaptrack to attach, with its per-iteration time, throughput and share of the memory bandwidth.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "weft/core/image.hpp"
#include "weft/harness/profile/bandwidth.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::harness {

// One iteration of a hot path on prepared input, and what it must move at least.
struct Workload {
  std::function<void()> iteration;
  double pixels = 0;  // input pixels per iteration, all planes
  double bytes = 0;   // input read once plus output written once
};

// Every hot path of hot_paths.def has a workload, <name>_workload in profile/<name>_workload.cpp: it prepares
// its input from a depth frame (mm) and returns the workload.
using WorkloadFactory = Workload (*)(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx);
struct ProfiledHotPath {
  const char* name;
  WorkloadFactory prepare;
};
std::span<const ProfiledHotPath> profiled_hot_paths();
#define WEFT_HOT_PATH(name, strict_fp) \
  Workload name##_workload(ConstImageView<std::uint16_t> depth, const ExecutionContext& ctx);
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH

struct ProfileOptions {
  std::string hot_path = "integral";
  std::string backend = "best";  // reference, simd, opencl or best
  double seconds = 5;
  int width = 0;  // 0: the input's own size
  int height = 0;
  std::string input;       // see load_depth_input()
  int threads = 0;         // 0: every core
  std::uint64_t seed = 1;  // of a generated frame
};

struct ProfileReport {
  std::string hot_path;
  std::string backend;  // the backend that ran
  std::string input;
  int width = 0;
  int height = 0;
  std::vector<double> iteration_ms;
  double median_ms = 0;
  double p90_ms = 0;
  double pixels = 0;  // per iteration
  double bytes = 0;   // per iteration
  double pixels_per_second() const { return median_ms > 0 ? pixels / (median_ms * 1e-3) : 0; }
  double gb_per_second() const { return median_ms > 0 ? bytes / (median_ms * 1e-3) * 1e-9 : 0; }
};

// Loads the input, prepares the workload (phase "prepare"), runs one warm-up iteration, then iterates for
// `seconds` (phase "iteration", one trace scope each). weft::Error for an unknown hot path or bad input.
ProfileReport profile(const ProfileOptions& options);

// Percentile (nearest rank) of unsorted values: 0.5 is the median, 0.9 the p90.
double percentile(std::vector<double> values, double fraction);

// The report as text; with a bandwidth measurement, its GB/s as a share of the triad figure.
std::string format_profile(const ProfileReport& report, const Bandwidth* bandwidth);
std::string format_bandwidth(const Bandwidth& bandwidth);

}  // namespace weft::harness
