// Surface normals: each fast backend against the reference on random organized clouds (the tolerance of
// harness/check/normals_check.cpp), at every SIMD target this CPU supports. Unusable backends are skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

using NormalsCrosscheck = UsableBackendTest<HotPath::normals>;

TEST_P(NormalsCrosscheck, RandomCloudsAgreeWithReference) {
  harness::CheckOptions options;
  options.cases = 40;
  options.seed = 2026;
  const harness::CheckResult r = harness::check_normals(GetParam(), options);
  EXPECT_EQ(r.cases, 40);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_GT(r.max_abs_error, 0.0) << "float integral sums cannot match double window sums to the last bit";
}

INSTANTIATE_TEST_SUITE_P(FastBackends, NormalsCrosscheck, testing::Values(Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
