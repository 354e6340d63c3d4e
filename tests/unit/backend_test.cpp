// Backend names, the execution context read from the environment, and the registry's choices.
#include <gtest/gtest.h>

#include <cstdlib>
#include <initializer_list>
#include <string>

#include "simd_target.hpp"
#include "weft/core/error.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

TEST(BackendNames, RoundTripAndBogusNamesFail) {
  for (Backend b : all_backends) EXPECT_EQ(parse_backend(to_string(b)), b);
  EXPECT_EQ(parse_backend("best"), std::nullopt);
  EXPECT_EQ(parse_backend(""), std::nullopt);
  EXPECT_THROW(parse_backend("cuda"), Error);
  EXPECT_EQ(parse_hot_path("integral"), HotPath::integral);
  try {
    parse_hot_path("fourier");
    FAIL() << "bogus hot path accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fourier"), std::string::npos);
  }
}

TEST(ExecutionContextFromEnvironment, ReadsBackendAndThreads) {
  setenv("WEFT_BACKEND", "reference", 1);
  setenv("WEFT_THREADS", "3", 1);
  const ExecutionContext ctx = ExecutionContext::from_environment();
  EXPECT_EQ(ctx.backend, Backend::reference);
  EXPECT_EQ(ctx.threads, 3);
  EXPECT_EQ(resolved_threads(ctx), 3);
  setenv("WEFT_THREADS", "two", 1);
  EXPECT_THROW(ExecutionContext::from_environment(), Error);
  setenv("WEFT_THREADS", "0", 1);
  EXPECT_THROW(ExecutionContext::from_environment(), Error);
  setenv("WEFT_BACKEND", "gpu", 1);
  unsetenv("WEFT_THREADS");
  EXPECT_THROW(ExecutionContext::from_environment(), Error);
  unsetenv("WEFT_BACKEND");
  EXPECT_EQ(ExecutionContext::from_environment().backend, std::nullopt);
  EXPECT_GE(resolved_threads(ExecutionContext{}), 1);
}

TEST(Registry, ListsEveryHotPathTimesEveryBackend) {
  const auto table = backend_table();
  EXPECT_EQ(table.size(), all_hot_paths.size() * all_backends.size());
  for (const auto& s : table) {
    EXPECT_FALSE(s.detail.empty()) << to_string(s.hot_path) << "/" << to_string(s.backend);
    if (s.backend == Backend::reference) {
      EXPECT_TRUE(s.usable);
    }
  }
}

TEST(Registry, ForcedBackendIsTheOneSelected) {
  for (Backend b : all_backends) {
    if (!backend_status(HotPath::integral, b).usable) continue;
    ExecutionContext ctx;
    ctx.backend = b;
    EXPECT_EQ(select_backend(HotPath::integral, ctx), b);
  }
}

TEST(Registry, SimdTargetCanBeForcedNarrowerAndBogusTargetsFail) {
  setenv("WEFT_SIMD_TARGET", "sse4.2", 1);
  EXPECT_EQ(backend_status(HotPath::integral, Backend::simd).detail, "sse4.2");
  setenv("WEFT_SIMD_TARGET", "neon", 1);
  const BackendStatus bogus = backend_status(HotPath::integral, Backend::simd);
  EXPECT_FALSE(bogus.usable);
  EXPECT_NE(bogus.detail.find("neon"), std::string::npos);
  unsetenv("WEFT_SIMD_TARGET");
  const std::string best = backend_status(HotPath::integral, Backend::simd).detail;
  EXPECT_TRUE(best == "sse4.2" || best == "avx2" || best == "avx512") << best;
}

// The dispatcher must check every extension a target's copies are compiled with, or a copy built with
// -mbmi2 could run on a CPU that has AVX2 but not BMI2 (cmake/WeftSimd.cmake keeps the one list).
TEST(SimdTarget, EachTargetRequiresEveryExtensionItIsCompiledWith) {
  const auto requires_all = [](simd::SimdTarget t, std::initializer_list<std::string_view> extensions) {
    const std::string features(simd::required_features(t));
    for (std::string_view e : extensions) {
      EXPECT_NE((" " + features + " ").find(" " + std::string(e) + " "), std::string::npos)
          << simd::to_string(t) << " does not check " << e << " (checks: " << features << ")";
    }
  };
  requires_all(simd::SimdTarget::sse4_2, {"sse4.2", "popcnt"});
  requires_all(simd::SimdTarget::avx2, {"avx2", "fma", "bmi2", "popcnt"});
  requires_all(simd::SimdTarget::avx512,
               {"avx512f", "avx512bw", "avx512dq", "avx512cd", "avx512vl", "fma", "bmi2", "popcnt"});
}

}  // namespace
}  // namespace weft
