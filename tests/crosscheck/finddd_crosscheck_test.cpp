// FINDDD: each fast backend bit-exact against the reference (descriptors, validity, error outcomes) on
// random dense, box and point-list cases, at every SIMD target this CPU supports and at several thread
// counts. An unusable backend is skipped visibly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "../usable_backend_test.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/finddd_cases.hpp"
#include "weft/kernels/finddd.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

using FindddCrosscheck = UsableBackendTest<HotPath::finddd>;

TEST_P(FindddCrosscheck, RandomCasesAreBitExact) {
  harness::CheckOptions options;
  options.cases = 40;
  options.seed = 2025;
  const harness::CheckResult r = harness::check_finddd(GetParam(), options);
  EXPECT_EQ(r.cases, 40);
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_EQ(r.max_abs_error, 0.0);
}

// A frame-sized case the random ones do not reach: 41 bins, the paper's s = 43, a wrinkled field with holes.
TEST_P(FindddCrosscheck, WrinkledFrameIsBitExact) {
  harness::CaseRandom random(17);
  Image<float> normals = harness::wrinkled_normals(161, 97, 4.0, 23.0, 0.7);
  harness::punch_nan_holes(normals, random, 6, 9);
  finddd::Params p;
  p.orientation_bins = 41;
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  const finddd::DescriptorImage expected = finddd::compute_dense(normals.view(), p, ctx);
  ctx.backend = GetParam();
  ctx.threads = 2;
  const finddd::DescriptorImage actual = finddd::compute_dense(normals.view(), p, ctx);
  EXPECT_TRUE(actual.valid == expected.valid);
  const std::size_t n =
      expected.descriptors.width() * std::size_t(expected.descriptors.height()) * p.descriptor_length();
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float e = expected.descriptors.data()[i], a = actual.descriptors.data()[i];
    differing += !(e == a || (std::isnan(e) && std::isnan(a)));
  }
  EXPECT_EQ(differing, 0u);
}

// The compact (uint8) output of the same frame, a box of it included: identical bytes and mask.
TEST_P(FindddCrosscheck, WrinkledFrameCompactIsBitExact) {
  harness::CaseRandom random(19);
  Image<float> normals = harness::wrinkled_normals(157, 101, 4.0, 19.0, 1.1);
  harness::punch_nan_holes(normals, random, 6, 9);
  finddd::Params p;
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  const finddd::CompactDescriptorImage expected = finddd::compute_dense_compact(normals.view(), p, ctx);
  const finddd::PixelBox box{13, 7, 120, 88};
  const finddd::CompactDescriptorImage expected_box = finddd::compute_in_box_compact(normals.view(), box, p, ctx);
  ctx.backend = GetParam();
  ctx.threads = 2;
  const finddd::CompactDescriptorImage actual = finddd::compute_dense_compact(normals.view(), p, ctx);
  EXPECT_TRUE(actual.valid == expected.valid);
  EXPECT_TRUE(actual.descriptors == expected.descriptors);
  const finddd::CompactDescriptorImage actual_box = finddd::compute_in_box_compact(normals.view(), box, p, ctx);
  EXPECT_TRUE(actual_box.valid == expected_box.valid);
  EXPECT_TRUE(actual_box.descriptors == expected_box.descriptors);
}

INSTANTIATE_TEST_SUITE_P(FastBackends, FindddCrosscheck, testing::Values(Backend::simd, Backend::opencl), backend_name);

}  // namespace
}  // namespace weft
