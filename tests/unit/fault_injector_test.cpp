// Fault injection: deterministic per seed, the stated rates, independent streams per kind, bad rates refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/hw_emul/fault_injector.hpp"

namespace weft::hw_emul {
namespace {

std::vector<bool> draws(FaultInjector& f, Fault kind, int n) {
  std::vector<bool> out;
  for (int i = 0; i < n; ++i) out.push_back(f.occurs(kind));
  return out;
}

TEST(FaultInjector, SameSeedSameFaults) {
  const FaultRates rates{0.3, 0.3, 0.3, 0.3, 0.3};
  FaultInjector a(11, rates), b(11, rates), c(12, rates);
  const auto da = draws(a, Fault::grasp_slip, 200);
  EXPECT_EQ(da, draws(b, Fault::grasp_slip, 200));
  EXPECT_NE(da, draws(c, Fault::grasp_slip, 200));
}

TEST(FaultInjector, RatesHold) {
  FaultInjector f(3, FaultRates{0.0, 1.0, 0.25, 0, 0});
  const auto never = draws(f, Fault::dropped_frame, 1000);
  const auto always = draws(f, Fault::noisy_frame, 1000);
  const auto quarter = draws(f, Fault::grasp_slip, 4000);
  EXPECT_EQ(std::count(never.begin(), never.end(), true), 0);
  EXPECT_EQ(std::count(always.begin(), always.end(), true), 1000);
  // Binomial(4000, 0.25): σ ≈ 27, so ±150 is more than 5σ.
  EXPECT_NEAR(static_cast<double>(std::count(quarter.begin(), quarter.end(), true)), 1000, 150);
  EXPECT_EQ(f.injected(Fault::noisy_frame), 1000);
}

TEST(FaultInjector, KindsDoNotDisturbEachOther) {
  const FaultRates rates{0.5, 0.5, 0.5, 0.5, 0.5};
  FaultInjector alone(5, rates), mixed(5, rates);
  const auto expected = draws(alone, Fault::ik_failure, 50);
  std::vector<bool> got;
  for (int i = 0; i < 50; ++i) {
    mixed.occurs(Fault::dropped_frame);  // camera frames between IK queries change nothing about them
    got.push_back(mixed.occurs(Fault::ik_failure));
  }
  EXPECT_EQ(got, expected);
}

TEST(FaultInjector, BadRatesAreRefused) {
  EXPECT_THROW(FaultInjector(1, FaultRates{-0.1, 0, 0, 0, 0}), Error);
  EXPECT_THROW(FaultInjector(1, FaultRates{0, 1.5, 0, 0, 0}), Error);
  EXPECT_THROW(FaultInjector(1, FaultRates{0, 0, std::nan(""), 0, 0}), Error);
}

}  // namespace
}  // namespace weft::hw_emul
