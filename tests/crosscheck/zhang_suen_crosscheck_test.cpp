// Zhang-Suen thinning: each fast backend bit-exact against the reference on random binary images, at
// every SIMD target this CPU supports and at several thread counts. An unusable backend is skipped visibly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/zhang_suen_cases.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft {
namespace {

using ZhangSuenCrosscheck = UsableBackendTest<HotPath::zhang_suen>;

TEST_P(ZhangSuenCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 80;
  options.seed = 2026;
  const harness::CheckResult r = harness::check_zhang_suen(GetParam(), options);
  EXPECT_EQ(r.cases, 80);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_EQ(r.max_abs_error, 0.0);
}

// A silhouette needs many iterations, so rows stop and start changing at different times: the case where
// skipping unchanged rows or words and sharing rows among threads could go wrong.
TEST_P(ZhangSuenCrosscheck, ThickShapesAgreeAtEveryThreadCount) {
  Image<std::uint8_t> image(203, 157);
  harness::fill_disc(image.view(), 90, 80, 60, 255);
  harness::draw_stroke(image.view(), 0, 0, 202, 156, 9, 7);
  harness::draw_stroke(image.view(), 202, 0, 120, 156, 3, 255);
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  const Image<std::uint8_t> expected = zhang_suen::thin(image.view(), ctx);
  ctx.backend = GetParam();
  for (int threads : {1, 2, 3, 5, 8}) {
    ctx.threads = threads;
    EXPECT_EQ(zhang_suen::thin(image.view(), ctx), expected) << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(FastBackends, ZhangSuenCrosscheck, testing::Values(Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
