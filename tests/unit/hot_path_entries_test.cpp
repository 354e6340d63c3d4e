// The one-entry rule of hot_paths.def: every hot path in all_hot_paths has its profile workload, its checker
// and benchmarks named "<name>/...", so a line added there without them fails here (or fails to link).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "weft/harness/bench/bench.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/profile/profile.hpp"
#include "weft/kernels/backend.hpp"

namespace weft {
namespace {

TEST(HotPathEntries, EveryHotPathHasOneProfileWorkload) {
  const auto profiled = harness::profiled_hot_paths();
  EXPECT_EQ(profiled.size(), all_hot_paths.size());
  for (HotPath h : all_hot_paths) {
    const auto named = [h](const harness::ProfiledHotPath& p) { return to_string(h) == p.name; };
    EXPECT_EQ(std::count_if(profiled.begin(), profiled.end(), named), 1) << to_string(h);
  }
}

TEST(HotPathEntries, EveryHotPathHasAChecker) {
  harness::CheckOptions options;
  options.cases = 1;
  for (HotPath h : all_hot_paths) {
    const harness::CheckResult r = harness::check(h, Backend::reference, options);
    EXPECT_EQ(r.hot_path, h) << to_string(h);
    EXPECT_EQ(r.cases, 1) << to_string(h);
    EXPECT_TRUE(r.passed) << to_string(h) << ": " << r.failure;
  }
}

TEST(HotPathEntries, EveryHotPathRegistersBenchmarksUnderItsName) {
  const std::vector<std::string> names = harness::list_benchmarks(".*");
  for (HotPath h : all_hot_paths) {
    const std::string prefix = std::string(to_string(h)) + "/";
    const auto ours = [&prefix](const std::string& name) { return name.starts_with(prefix); };
    EXPECT_TRUE(std::any_of(names.begin(), names.end(), ours)) << "no benchmark named " << prefix << "...";
  }
}

}  // namespace
}  // namespace weft
