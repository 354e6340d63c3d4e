// Matching and judging two benchmark runs (weft compare's library), on synthetic repetitions with a fixed seed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/harness/bench/compare.hpp"
#include "weft/harness/check/random_cases.hpp"

namespace weft::harness {
namespace {

// `reps` repetitions around `median_ms` with ±2 % uniform noise.
BenchmarkSamples samples(const std::string& name, double median_ms, int reps, CaseRandom& random) {
  BenchmarkSamples s{name, {}};
  for (int i = 0; i < reps; ++i) s.real_time_ms.push_back(median_ms * random.uniform(0.98, 1.02));
  return s;
}

std::vector<BenchmarkSamples> run(std::uint64_t seed, double slowdown_of_b = 1.0, int reps = 10) {
  CaseRandom random(seed);
  return {samples("integral/simd/640x480/planes:1/threads:1", 0.5, reps, random),
          samples("integral/simd/640x480/planes:13/threads:1", 6.0 * slowdown_of_b, reps, random),
          samples("integral/reference/640x480/planes:1/threads:1", 2.0, reps, random)};
}

const BenchmarkChange& find(const Comparison& c, const std::string& name) {
  for (const auto& change : c.changes) {
    if (change.name == name) return change;
  }
  throw Error(ErrorCode::invalid_argument, name + " not compared");
}

TEST(Compare, AnUnchangedRerunPasses) {
  const Comparison c = compare_benchmarks(run(1), run(2), {});
  ASSERT_EQ(c.changes.size(), 3u);
  for (const auto& change : c.changes) EXPECT_NE(change.verdict, Verdict::slower) << change.name;
  EXPECT_FALSE(c.regressed());
  EXPECT_TRUE(c.vanished.empty());
  EXPECT_TRUE(c.appeared.empty());
}

TEST(Compare, FlagsExactlyTheSlowedBenchmark) {
  const Comparison c = compare_benchmarks(run(1), run(2, 1.2), {});
  EXPECT_TRUE(c.regressed());
  for (const auto& change : c.changes) {
    const bool slowed = change.name == "integral/simd/640x480/planes:13/threads:1";
    EXPECT_EQ(change.verdict == Verdict::slower, slowed) << change.name;
  }
  const BenchmarkChange& slowed = find(c, "integral/simd/640x480/planes:13/threads:1");
  EXPECT_NEAR(slowed.change, 0.2, 0.05);
  EXPECT_LT(slowed.p_value, 1e-3);  // 10 against 10, completely separated
}

TEST(Compare, ASpeedUpIsReportedButDoesNotFail) {
  const Comparison c = compare_benchmarks(run(1), run(2, 0.7), {});
  EXPECT_EQ(find(c, "integral/simd/640x480/planes:13/threads:1").verdict, Verdict::faster);
  EXPECT_FALSE(c.regressed());
}

TEST(Compare, ASignificantSlowdownWithinTheThresholdPasses) {
  CompareOptions options;
  options.threshold = 0.25;
  const Comparison c = compare_benchmarks(run(1), run(2, 1.2), options);
  EXPECT_EQ(find(c, "integral/simd/640x480/planes:13/threads:1").verdict, Verdict::unchanged);
  EXPECT_FALSE(c.regressed());
}

TEST(Compare, ARenamedBenchmarkIsVanishedAndNewNotCompared) {
  std::vector<BenchmarkSamples> next = run(2, 1.5);
  next[1].name = "integral/simd/640x480/planes:13/variant:tiled/threads:1";
  const Comparison c = compare_benchmarks(run(1), next, {});
  EXPECT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.vanished, std::vector<std::string>{"integral/simd/640x480/planes:13/threads:1"});
  EXPECT_EQ(c.appeared, std::vector<std::string>{"integral/simd/640x480/planes:13/variant:tiled/threads:1"});
  EXPECT_FALSE(c.regressed());
}

TEST(Compare, TooFewRepetitionsClaimNoSignificance) {
  const Comparison c = compare_benchmarks(run(1, 1.0, 3), run(2, 2.0, 3), {});
  const BenchmarkChange& change = find(c, "integral/simd/640x480/planes:13/threads:1");
  EXPECT_NEAR(change.change, 1.0, 0.1);
  EXPECT_EQ(change.verdict, Verdict::too_few_repetitions);
  EXPECT_FALSE(c.regressed());
}

TEST(Compare, ThresholdParsing) {
  EXPECT_DOUBLE_EQ(parse_threshold("5%"), 0.05);
  EXPECT_DOUBLE_EQ(parse_threshold("5"), 0.05);
  EXPECT_DOUBLE_EQ(parse_threshold("0.5%"), 0.005);
  EXPECT_THROW(parse_threshold("five"), Error);
  EXPECT_THROW(parse_threshold("-3%"), Error);
  EXPECT_THROW(parse_threshold("%"), Error);
}

}  // namespace
}  // namespace weft::harness
