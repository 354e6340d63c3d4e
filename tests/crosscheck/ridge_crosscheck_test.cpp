// The ridge filter: each fast backend bit-exact against the reference, every plane and the non-maxima
// suppression and pruned points built on them, on random height maps (odd sizes, NaN holes, steps, extreme
// magnitudes, random scales and pyramid levels), and at every thread count. An unusable backend is skipped
// visibly.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/ridge_cases.hpp"
#include "weft/kernels/registry.hpp"
#include "weft/kernels/ridge.hpp"

namespace weft {
namespace {

using RidgeCrosscheck = UsableBackendTest<HotPath::ridge>;

TEST_P(RidgeCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 60;
  options.seed = 2028;
  const harness::CheckResult r = harness::check_ridge(GetParam(), options);
  EXPECT_EQ(r.cases, 60);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_EQ(r.max_abs_error, 0.0);
}

// The simd schedule cuts the image into one strip per thread, each recomputing the rows of its neighbours
// it depends on, at every pyramid level; with 1 to 7 threads on a 211-row image (strips down to 30 rows,
// less than the 2r + 1 = 49 rows σ = 8 reads at full resolution) every plane must still be the reference's
// to the bit, with 0, 1 and 2 pyramid levels (σ 1.5 at level 0, 3 at level 1, 8 at level 2 and 1).
TEST_P(RidgeCrosscheck, StripsMatchTheReferenceAtEveryThreadCount) {
  Image<float> h(83, 211, 1, 0.2f);
  harness::add_fold(h.view(), {40, 100, 30, 4, 0.05});
  harness::add_fold(h.view(), {20, 20, 100, 2, 0.03});
  harness::add_fold(h.view(), {70, 205, 0, 6, 0.04});  // across the last rows
  harness::add_noise(h.view(), 0.002, 9);
  for (int y = 60; y < 64; ++y) h.at(10, y) = std::numeric_limits<float>::quiet_NaN();
  for (int levels = 0; levels <= ridge::max_pyramid_levels; ++levels) {
    const ridge::Params params{{1.5f, 3.0f, 8.0f}, levels};
    ExecutionContext reference;
    reference.backend = Backend::reference;
    const Image<float> expected = ridge::filter(h.view(), params, reference);
    for (int threads = 1; threads <= 7; ++threads) {
      ExecutionContext ctx;
      ctx.backend = GetParam();
      ctx.threads = threads;
      const Image<float> maps = ridge::filter(h.view(), params, ctx);
      EXPECT_EQ(std::memcmp(maps.data(), expected.data(), sizeof(float) * 83 * 211 * ridge::plane_count), 0)
          << threads << " threads, " << levels << " levels";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FastBackends, RidgeCrosscheck, testing::Values(Backend::simd, Backend::opencl), backend_name);

}  // namespace
}  // namespace weft
