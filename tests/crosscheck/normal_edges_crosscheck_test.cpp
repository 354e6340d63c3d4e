// Normal-based edges: each fast backend bit-exact against the reference on random depth sequences (odd
// sizes, holes of every kind, extreme depths, thresholds at ±1 and 0), and independent of the thread count on
// a sequence whose rows are shared unevenly among threads. An unusable backend is skipped visibly.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/normal_edges.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

using NormalEdgesCrosscheck = UsableBackendTest<HotPath::normal_edges>;

TEST_P(NormalEdgesCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 60;
  options.seed = 2027;
  const harness::CheckResult r = harness::check_normal_edges(GetParam(), options);
  EXPECT_EQ(r.cases, 60);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_EQ(r.max_abs_error, 0.0);
}

// Three frames of a wavy surface with a step, NaN holes and a hole-free border row, on 211×173 (prime-ish
// sides, so no thread gets a whole number of vector widths or rows), radius 2: the spatial window and the
// 8-neighbourhood reach across every strip boundary.
Image<float> uneven_sequence() {
  harness::CaseRandom random(31);
  Image<float> frames(211, 173, 3);
  for (int i = 0; i < frames.planes(); ++i)
    for (int y = 0; y < frames.height(); ++y)
      for (int x = 0; x < frames.width(); ++x) {
        const bool hole = y > 0 && random.chance(0.02);
        const float step = x > 120 ? 0.3f : 0.0f;
        frames.at(x, y, i) = hole ? std::numeric_limits<float>::quiet_NaN()
                                  : 1.2f + step + 0.01f * static_cast<float>(random.uniform(-1, 1)) +
                                        0.0005f * static_cast<float>(x + 2 * y);
      }
  return frames;
}

TEST_P(NormalEdgesCrosscheck, ResultDoesNotDependOnThreadCount) {
  const Image<float> frames = uneven_sequence();
  CameraIntrinsics camera;
  camera.width = frames.width();
  camera.height = frames.height();
  camera.cx = 100.5;
  camera.cy = 90.25;
  normal_edges::Params params;
  params.spatial_radius = 2;
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  const Image<std::uint8_t> expected = normal_edges::detect(frames.view(), camera, params, ctx);
  const std::uint8_t* first = expected.data();
  ASSERT_GT(std::count(first, first + expected.width() * expected.height(), normal_edges::edge_value), 0)
      << "the step must give edges, or agreement proves little";
  ctx.backend = GetParam();
  for (int threads : {1, 2, 3, 5, 8}) {
    ctx.threads = threads;
    EXPECT_EQ(normal_edges::detect(frames.view(), camera, params, ctx), expected) << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(FastBackends, NormalEdgesCrosscheck, testing::Values(Backend::simd, Backend::opencl),
                         backend_name);

}  // namespace
}  // namespace weft
