// The fast PCA projection (Eigen GEMM in fixed pixel blocks) against the reference loop: within the bound
// stated in weft/kernels/descriptor_pca.hpp on real FINDDD descriptors of random cases and on arbitrary
// extreme-valued inputs with odd sizes (block tails), NaN exactly at invalid pixels, and the same bits for 1
// and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "weft/core/error.hpp"
#include "weft/harness/check/finddd_cases.hpp"
#include "weft/kernels/descriptor_pca.hpp"

namespace weft {
namespace {

ExecutionContext on(Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  return ctx;
}

// Bit equality (NaNs included, which operator== would call unequal).
bool same_bits(const Image<float>& a, const Image<float>& b) {
  return a.width() == b.width() && a.height() == b.height() && a.planes() == b.planes() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * a.width() * a.height() * a.planes()) == 0;
}

// Every value: NaN exactly where the pixel is invalid, else within the stated bound of the reference.
void expect_within_bound(const finddd::DescriptorImage& d, const finddd::Pca& pca, const std::string& what) {
  const Image<float> ref = finddd::project(d, pca, on(Backend::reference, 1));
  const Image<float> fast = finddd::project(d, pca, on(Backend::simd, 1));
  EXPECT_TRUE(same_bits(finddd::project(d, pca, on(Backend::simd, 2)), fast))
      << what << ": thread count changed the bits";
  int failures = 0;
  for (int y = 0; y < d.valid.height() && failures < 5; ++y) {
    for (int x = 0; x < d.valid.width() && failures < 5; ++x) {
      for (int k = 0; k < pca.dimensions; ++k) {
        if (d.valid.at(x, y) == 0) {
          failures += !(std::isnan(ref.at(x, y, k)) && std::isnan(fast.at(x, y, k)));
          continue;
        }
        const double error = std::abs(static_cast<double>(fast.at(x, y, k)) - ref.at(x, y, k));
        const double bound = finddd::projection_bound(d.descriptors.view(), pca, x, y, k);
        if (!(error <= bound)) {
          ADD_FAILURE() << what << " pixel (" << x << ", " << y << ") plane " << k << ": |" << fast.at(x, y, k) << " - "
                        << ref.at(x, y, k) << "| = " << error << " > " << bound;
          ++failures;
        }
      }
    }
  }
  EXPECT_EQ(failures, 0) << what;
}

TEST(DescriptorPcaCrosscheck, RandomFindddCasesAgreeWithinTheBound) {
  harness::CaseRandom random(11);
  int checked = 0;
  for (int index = 0; index < 30; ++index) {
    harness::FindddCase c = harness::random_finddd_case(random, index);
    finddd::DescriptorImage d;
    try {
      d = finddd::compute_dense(c.normals.view(), c.params);
    } catch (const Error&) {
      continue;  // too small or all-NaN: FINDDD's own errors, tested with FINDDD
    }
    int valid = 0;
    for (int y = 0; y < d.valid.height(); ++y)
      for (int x = 0; x < d.valid.width(); ++x) valid += d.valid.at(x, y);
    if (valid < 2) continue;  // a fit needs two descriptors (descriptor_pca_test checks the error)
    finddd::PcaFitParams fit;
    fit.dimensions = static_cast<int>(random.integer(1, std::min(33, c.params.descriptor_length())));
    fit.samples = static_cast<int>(random.integer(2, 500));
    fit.seed = random.bits();
    expect_within_bound(d, finddd::fit_pca(d, c.params, fit), c.description);
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// Arbitrary values far outside a descriptor's [0, 1], odd sizes around the 1024-pixel block, random holes.
TEST(DescriptorPcaCrosscheck, ExtremeValuesAndOddSizesAgreeWithinTheBound) {
  harness::CaseRandom random(12);
  for (const auto& [w, h] : {std::pair{1, 1}, {7, 3}, {33, 31}, {1023, 1}, {1025, 1}, {97, 45}}) {
    finddd::Pca pca;
    pca.descriptor_params.orientation_bins = 13;
    pca.descriptor_params.cells_per_side = static_cast<int>(random.integer(1, 4));
    pca.dimensions = static_cast<int>(random.integer(1, pca.input_length()));
    for (int j = 0; j < pca.input_length(); ++j) pca.mean.push_back(static_cast<float>(random.uniform(-1e3, 1e3)));
    for (int i = 0; i < pca.dimensions * pca.input_length(); ++i) {
      pca.components.push_back(static_cast<float>(random.uniform(-1, 1)));
    }
    pca.variances.assign(static_cast<std::size_t>(pca.dimensions), 1.0);
    finddd::DescriptorImage d{Image<float>(w, h, pca.input_length()), Image<std::uint8_t>(w, h)};
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        d.valid.at(x, y) = random.chance(0.8) ? 1 : 0;
        const double scale = std::pow(10.0, random.integer(-30, 30));
        for (int j = 0; j < pca.input_length(); ++j) {
          d.descriptors.at(x, y, j) = d.valid.at(x, y) ? static_cast<float>(random.uniform(-1, 1) * scale) : NAN;
        }
      }
    }
    expect_within_bound(d, pca, std::to_string(w) + "x" + std::to_string(h));
  }
}

}  // namespace
}  // namespace weft
