// The U test of `weft compare` against values worked out by hand and textbook examples.
#include <gtest/gtest.h>

#include <vector>

#include "weft/core/error.hpp"
#include "weft/harness/bench/mann_whitney.hpp"

namespace weft::harness {
namespace {

// Complete separation of 3 against 3: U = 0 and 9, mean 4.5, variance 3·3·7/12 = 5.25,
// z = (9 − 4.5 − 0.5)/√5.25 = 1.7457, p = erfc(z/√2) = 0.080856.
TEST(MannWhitney, CompleteSeparationOfThreeAgainstThree) {
  const MannWhitneyResult r = mann_whitney_u({1, 2, 3}, {4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u_first, 0);
  EXPECT_DOUBLE_EQ(r.u_second, 9);
  EXPECT_NEAR(r.z, 1.7457431, 1e-6);
  EXPECT_NEAR(r.p_value, 0.0808555984, 1e-9);
}

// SciPy's documented example (mannwhitneyu, method="asymptotic"): ages of 5 males and 4 females,
// U1 = 17 and p = 0.11134688653314041.
TEST(MannWhitney, SciPyDocumentationExample) {
  const MannWhitneyResult r = mann_whitney_u({19, 22, 16, 29, 24}, {20, 11, 17, 12});
  EXPECT_DOUBLE_EQ(r.u_first, 17);
  EXPECT_DOUBLE_EQ(r.u_second, 3);
  EXPECT_NEAR(r.p_value, 0.11134688653314041, 1e-12);
}

// The tortoise-and-hare race of the textbook illustration: finishing order T H H H H H T T T T T H, as
// finishing places. U = 25 for the tortoises and 11 for the hares; mean 18, variance 6·6·13/12 = 39,
// z = (25 − 18 − 0.5)/√39, p = 0.297953.
TEST(MannWhitney, TortoiseAndHare) {
  const std::vector<double> tortoises{1, 7, 8, 9, 10, 11};
  const std::vector<double> hares{2, 3, 4, 5, 6, 12};
  const MannWhitneyResult r = mann_whitney_u(tortoises, hares);
  EXPECT_DOUBLE_EQ(r.u_first, 25);
  EXPECT_DOUBLE_EQ(r.u_second, 11);
  EXPECT_NEAR(r.p_value, 0.2979530616, 1e-9);
}

// Ties share mean ranks: {1,2,2,3} vs {2,3,3,4} ranks 1,3,3,6 | 3,6,6,8, so R1 = 13, U1 = 3, U2 = 13. Two
// groups of three ties give Σ(t³−t) = 48; variance 4·4/12·(9 − 48/56) = 10.857143, p = 0.172034.
TEST(MannWhitney, TieCorrection) {
  const MannWhitneyResult r = mann_whitney_u({1, 2, 2, 3}, {2, 3, 3, 4});
  EXPECT_DOUBLE_EQ(r.u_first, 3);
  EXPECT_DOUBLE_EQ(r.u_second, 13);
  EXPECT_NEAR(r.z, (13 - 8 - 0.5) / 3.2950196, 1e-6);
  EXPECT_NEAR(r.p_value, 0.1720337089, 1e-9);
}

TEST(MannWhitney, SymmetricInItsArguments) {
  const MannWhitneyResult a = mann_whitney_u({5, 1, 9, 3}, {2, 8, 7});
  const MannWhitneyResult b = mann_whitney_u({2, 8, 7}, {5, 1, 9, 3});
  EXPECT_DOUBLE_EQ(a.u_first, b.u_second);
  EXPECT_DOUBLE_EQ(a.p_value, b.p_value);
}

TEST(MannWhitney, IdenticalSamplesGiveNoEvidence) {
  EXPECT_DOUBLE_EQ(mann_whitney_u({4, 4, 4}, {4, 4, 4, 4}).p_value, 1.0);
  // Same values in both: U1 = U2 = n1·n2/2, the continuity correction keeps p at 1.
  EXPECT_DOUBLE_EQ(mann_whitney_u({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}).p_value, 1.0);
}

TEST(MannWhitney, TenAgainstTenSeparatedIsHighlySignificant) {
  std::vector<double> base, slow;
  for (int i = 0; i < 10; ++i) {
    base.push_back(1.0 + 0.01 * i);
    slow.push_back(2.0 + 0.01 * i);
  }
  // z = (100 − 50 − 0.5)/√(100·21/12) = 3.7418, p = 1.827e-4.
  EXPECT_NEAR(mann_whitney_u(base, slow).p_value, 1.8267e-4, 1e-7);
}

TEST(MannWhitney, EmptySampleIsAnError) {
  EXPECT_THROW(mann_whitney_u({}, {1, 2}), Error);
  EXPECT_THROW(mann_whitney_u({1}, {}), Error);
}

}  // namespace
}  // namespace weft::harness
