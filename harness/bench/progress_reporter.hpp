// Google Benchmark's console table with weft's progress line under it (progress.hpp): after each finished
// repetition, how many of the sweep's runs are done and the time left.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "weft/harness/common/progress.hpp"

namespace weft::harness {

class ProgressReporter : public benchmark::ConsoleReporter {
 public:
  // `runs`: benchmarks × repetitions that the sweep will report.
  explicit ProgressReporter(std::size_t runs);
  void ReportRuns(const std::vector<Run>& report) override;

 private:
  Progress progress_;
  std::size_t done_ = 0;
};

}  // namespace weft::harness
