// Every registered hot path, through the same `weft check` machinery: each fast backend bit-exact (or within
// the hot path's stated tolerance) against the reference, and every SIMD target this CPU supports forced
// one at a time. A new hot path is covered here as soon as it is in the registry and has a checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <tuple>

#include "weft/harness/check/check.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

// Sets WEFT_SIMD_TARGET for one scope.
class ScopedSimdTarget {
 public:
  explicit ScopedSimdTarget(const char* target) { setenv("WEFT_SIMD_TARGET", target, 1); }
  ~ScopedSimdTarget() { unsetenv("WEFT_SIMD_TARGET"); }
  ScopedSimdTarget(const ScopedSimdTarget&) = delete;
  ScopedSimdTarget& operator=(const ScopedSimdTarget&) = delete;
};

harness::CheckResult run_check(HotPath hot_path, Backend backend, int cases, std::uint64_t seed) {
  harness::CheckOptions options;
  options.cases = cases;
  options.seed = seed;
  return harness::check(hot_path, backend, options);
}

class EveryHotPath : public testing::TestWithParam<std::tuple<HotPath, Backend>> {};

TEST_P(EveryHotPath, FastBackendAgreesWithReference) {
  const auto [hot_path, backend] = GetParam();
  const BackendStatus s = backend_status(hot_path, backend);
  if (!s.usable) GTEST_SKIP() << to_string(backend) << " unusable here: " << s.detail;
  const harness::CheckResult r = run_check(hot_path, backend, 40, 2024);
  EXPECT_EQ(r.cases, 40);
  EXPECT_TRUE(r.passed) << r.tolerance << ": " << r.failure;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryHotPath,
                         testing::Combine(testing::ValuesIn(all_hot_paths),
                                          testing::Values(Backend::simd, Backend::opencl)),
                         [](const auto& param_info) {
                           return std::string(to_string(std::get<0>(param_info.param))) + "_" +
                                  std::string(to_string(std::get<1>(param_info.param)));
                         });

class EverySimdTarget : public testing::TestWithParam<std::tuple<HotPath, const char*>> {};

TEST_P(EverySimdTarget, ForcedTargetAgreesWithReference) {
  const auto [hot_path, target] = GetParam();
  const ScopedSimdTarget scoped(target);
  const BackendStatus s = backend_status(hot_path, Backend::simd);
  if (!s.usable) GTEST_SKIP() << target << " not supported by this CPU: " << s.detail;
  EXPECT_EQ(s.detail, target);  // the forced target really is the one running
  const harness::CheckResult r = run_check(hot_path, Backend::simd, 15, 99);
  EXPECT_TRUE(r.passed) << r.tolerance << ": " << r.failure;
}

INSTANTIATE_TEST_SUITE_P(Registry, EverySimdTarget,
                         testing::Combine(testing::ValuesIn(all_hot_paths),
                                          testing::Values("sse4.2", "avx2", "avx512")),
                         [](const auto& param_info) {
                           std::string target = std::get<1>(param_info.param);
                           target.erase(std::remove(target.begin(), target.end(), '.'), target.end());
                           return std::string(to_string(std::get<0>(param_info.param))) + "_" + target;
                         });

}  // namespace
}  // namespace weft
