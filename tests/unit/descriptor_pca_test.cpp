// FINDDD's PCA: the fit (orthonormal axes by decreasing variance, repeatable from a seed), the versioned file
// (round trip; corrupt, truncated, wrong-version and foreign files refused) and bad arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../scratch_path.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/finddd_cases.hpp"
#include "weft/kernels/descriptor_pca.hpp"

namespace weft {
namespace {

finddd::Params params() {
  finddd::Params p;
  p.support_side = 21;
  return p;
}

finddd::DescriptorImage wrinkled_descriptors() {
  return finddd::compute_dense(harness::wrinkled_normals(160, 120, 5.0, 29.0, 0.4).view(), params());
}

finddd::PcaFitParams fit33() {
  finddd::PcaFitParams fit;
  fit.samples = 4000;
  fit.seed = 5;
  return fit;
}

std::string temp_file(const std::string& name) { return testing_scratch::scratch_path("weft_pca_test_", name); }

std::string read_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(DescriptorPca, AxesAreOrthonormalByDecreasingVarianceAndRepeatFromTheSeed) {
  const finddd::DescriptorImage d = wrinkled_descriptors();
  const finddd::Pca pca = finddd::fit_pca(d, params(), fit33());
  ASSERT_EQ(pca.dimensions, 33);
  ASSERT_EQ(pca.components.size(), 33u * 208u);
  const int L = pca.input_length();
  for (int a = 0; a < pca.dimensions; ++a) {
    if (a > 0) {
      EXPECT_LE(pca.variances[a], pca.variances[a - 1]);
    }
    for (int b = a; b < pca.dimensions; ++b) {
      double dot = 0;
      for (int j = 0; j < L; ++j) dot += double(pca.components[a * L + j]) * pca.components[b * L + j];
      EXPECT_NEAR(dot, a == b ? 1.0 : 0.0, 1e-5) << a << " " << b;
    }
  }
  // The mean of L1-normalized non-negative descriptors is itself non-negative and sums to 1.
  double mean_sum = 0;
  for (const float m : pca.mean) mean_sum += m;
  EXPECT_NEAR(mean_sum, 1.0, 1e-4);
  const finddd::Pca again = finddd::fit_pca(d, params(), fit33());
  EXPECT_EQ(again.components, pca.components);
  EXPECT_EQ(again.mean, pca.mean);
}

TEST(DescriptorPca, ProjectionOfTheMeanIsZeroAndOfAnAxisIsItsUnitVector) {
  finddd::Pca pca = finddd::fit_pca(wrinkled_descriptors(), params(), fit33());
  const int L = pca.input_length();
  finddd::DescriptorImage d{Image<float>(2, 1, L), Image<std::uint8_t>(2, 1, 1, 1)};
  for (int j = 0; j < L; ++j) {
    d.descriptors.at(0, 0, j) = pca.mean[j];
    d.descriptors.at(1, 0, j) = pca.mean[j] + pca.components[j];  // mean + axis 0
  }
  for (const Backend b : {Backend::reference, Backend::simd}) {
    ExecutionContext ctx;
    ctx.backend = b;
    const Image<float> y = finddd::project(d, pca, ctx);
    for (int k = 0; k < pca.dimensions; ++k) {
      EXPECT_NEAR(y.at(0, 0, k), 0.0f, 1e-6);
      EXPECT_NEAR(y.at(1, 0, k), k == 0 ? 1.0f : 0.0f, 1e-5);
    }
  }
}

TEST(DescriptorPca, SavedFilesLoadBackBitForBit) {
  const finddd::Pca pca = finddd::fit_pca(wrinkled_descriptors(), params(), fit33());
  const std::string path = temp_file("roundtrip.pca");
  finddd::save_pca(pca, path);
  const finddd::Pca loaded = finddd::load_pca(path);
  EXPECT_EQ(loaded.dimensions, pca.dimensions);
  EXPECT_EQ(loaded.descriptor_params.orientation_bins, 13);
  EXPECT_EQ(loaded.descriptor_params.support_side, 21);
  EXPECT_EQ(loaded.mean, pca.mean);
  EXPECT_EQ(loaded.components, pca.components);
  EXPECT_EQ(loaded.variances, pca.variances);
  std::filesystem::remove(path);
}

void expect_bad_file(const std::string& path, const std::string& reason) {
  try {
    (void)finddd::load_pca(path);
    ADD_FAILURE() << "loaded " << path;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::bad_file) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(DescriptorPca, CorruptTruncatedForeignAndNewerFilesAreRefused) {
  const finddd::Pca pca = finddd::fit_pca(wrinkled_descriptors(), params(), fit33());
  const std::string good = temp_file("good.pca"), bad = temp_file("bad.pca");
  finddd::save_pca(pca, good);
  const std::string bytes = read_bytes(good);

  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  write_bytes(bad, flipped);
  expect_bad_file(bad, "checksum");
  write_bytes(bad, bytes.substr(0, bytes.size() - 9));
  expect_bad_file(bad, "truncated");
  write_bytes(bad, bytes + "x");
  expect_bad_file(bad, "trailing");
  write_bytes(bad, "P5\n1 1\n255\n");
  expect_bad_file(bad, "magic");
  std::string newer = bytes;
  newer[8] = 2;  // the version follows the 8-byte magic
  write_bytes(bad, newer);
  expect_bad_file(bad, "version 2");
  expect_bad_file(temp_file("missing.pca"), "cannot open");
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(DescriptorPca, BadArgumentsAreRefused) {
  const finddd::DescriptorImage d = wrinkled_descriptors();
  finddd::PcaFitParams fit = fit33();
  fit.dimensions = 0;
  EXPECT_THROW(finddd::fit_pca(d, params(), fit), Error);
  fit.dimensions = 209;
  EXPECT_THROW(finddd::fit_pca(d, params(), fit), Error);
  finddd::Params other = params();
  other.orientation_bins = 41;
  EXPECT_THROW(finddd::fit_pca(d, other, fit33()), Error);  // 208 planes, 656 expected
  finddd::DescriptorImage none{Image<float>(4, 4, 208), Image<std::uint8_t>(4, 4)};
  EXPECT_THROW(finddd::fit_pca(none, params(), fit33()), Error);  // no valid descriptor

  const finddd::Pca pca = finddd::fit_pca(d, params(), fit33());
  Image<float> wrong(d.descriptors.width() + 1, d.descriptors.height(), pca.dimensions);
  EXPECT_THROW(finddd::project(d.descriptors.view(), d.valid.view(), pca, wrong.view()), Error);
  finddd::DescriptorImage short_planes{Image<float>(4, 4, 100), Image<std::uint8_t>(4, 4)};
  EXPECT_THROW(finddd::project(short_planes, pca), Error);
}

}  // namespace
}  // namespace weft
