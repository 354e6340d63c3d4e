// `weft compare`: two Google Benchmark JSON runs matched by benchmark name, each median's change judged by
// a Mann-Whitney U test over the repetitions (mann_whitney.hpp), and the benchmarks that appeared or vanished.
#pragma once

#include <string>
#include <vector>

#include "weft/harness/bench/bench_results.hpp"

namespace weft::harness {

struct CompareOptions {
  double threshold = 0.05;  // a slowdown must exceed this fraction of the base median to fail the run
  double alpha = 0.05;      // ... and have a two-sided U-test p-value below alpha
  // Below this many repetitions on either side no significance is claimed. With 5 against 5 the smallest
  // p-value the normal approximation can reach is 0.012 (complete separation), with 4 against 4 it is
  // 0.030 and with 3 against 3 0.081, so fewer than 5 cannot meet alpha = 0.05 with any margin; Google
  // Benchmark's compare.py likewise warns below 9.
  int min_repetitions = 5;
};

enum class Verdict {
  slower,               // significant and beyond the threshold: a regression (exit code 1)
  faster,               // significant and beyond the threshold the other way
  unchanged,            // not significant, or significant but within the threshold
  too_few_repetitions,  // fewer than min_repetitions on a side: the change is shown but not judged
};
const char* to_string(Verdict verdict);

struct BenchmarkChange {
  std::string name;
  double base_median_ms = 0;
  double new_median_ms = 0;
  double change = 0;   // (new − base) / base: +0.10 is 10 % slower
  double p_value = 1;  // two-sided U test of base's repetitions against new's
  int base_repetitions = 0;
  int new_repetitions = 0;
  Verdict verdict = Verdict::unchanged;
};

struct Comparison {
  std::vector<BenchmarkChange> changes;  // benchmarks present in both runs, in the new run's order
  std::vector<std::string> vanished;     // in base only
  std::vector<std::string> appeared;     // in new only
  bool regressed() const;                // some benchmark's verdict is `slower`
};

Comparison compare_benchmarks(const std::vector<BenchmarkSamples>& base, const std::vector<BenchmarkSamples>& next,
                              const CompareOptions& options);

// "5%", "5" (both five percent) or "0.5%"; weft::Error(invalid_argument) for anything else or a negative value.
double parse_threshold(const std::string& text);

// The comparison as a fixed-width table, then the lists of vanished and new benchmarks.
std::string format_comparison(const Comparison& comparison, const CompareOptions& options);
// The same as JSON: {"threshold", "alpha", "min_repetitions", "regressed", "changes": [...], "vanished",
// "appeared"}.
std::string comparison_json(const Comparison& comparison, const CompareOptions& options);

// A bar chart of each median's change in percent, coloured by verdict, with the threshold drawn as lines.
void write_comparison_chart(const Comparison& comparison, const CompareOptions& options, const std::string& png_path);

}  // namespace weft::harness
