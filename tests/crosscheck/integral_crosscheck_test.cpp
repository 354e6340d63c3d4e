// Integral images: each fast backend bit-exact against the reference, on random cases, at every SIMD target
// this CPU supports and at several thread counts. An unusable backend is skipped visibly.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/integral.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

using IntegralCrosscheck = UsableBackendTest<HotPath::integral>;

TEST_P(IntegralCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 60;
  options.seed = 2024;
  const harness::CheckResult r = harness::check_integral(GetParam(), options);
  EXPECT_EQ(r.cases, 60);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_EQ(r.max_abs_error, 0.0);
}

Image<float> random_floats(int width, int height, int planes, std::uint64_t seed) {
  harness::CaseRandom random(seed);
  Image<float> image(width, height, planes);
  for (int p = 0; p < planes; ++p)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) image.at(x, y, p) = static_cast<float>(random.uniform(-1e6, 1e6));
  return image;
}

bool same_bits(const Image<double>& a, const Image<double>& b) {
  return a.width() == b.width() && a.height() == b.height() && a.planes() == b.planes() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.width() * a.height() * a.planes()) == 0;
}

TEST_P(IntegralCrosscheck, ResultDoesNotDependOnThreadCount) {
  const Image<float> src = random_floats(331, 97, 5, 11);
  ExecutionContext ctx;
  ctx.backend = GetParam();
  ctx.threads = 1;
  const Image<double> one = integral::compute<double>(src.view(), ctx);
  for (int threads : {2, 3, 4, 7}) {
    ctx.threads = threads;
    EXPECT_TRUE(same_bits(one, integral::compute<double>(src.view(), ctx))) << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(FastBackends, IntegralCrosscheck, testing::Values(Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
