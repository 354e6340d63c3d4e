// Integral images: the reference's defining properties, and every bad input refused with a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "weft/core/error.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/integral.hpp"

namespace weft {
namespace {

ExecutionContext reference_only() {
  ExecutionContext ctx;
  ctx.backend = Backend::reference;
  return ctx;
}

template <class Fn>
ErrorCode error_code_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "expected weft::Error";
  return ErrorCode::device_failure;
}

TEST(IntegralReference, SmallExampleByHand) {
  Image<std::uint8_t> src(3, 2);
  const std::uint8_t values[2][3] = {{1, 2, 3}, {4, 5, 6}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) src.at(x, y) = values[y][x];
  const Image<std::int32_t> t = integral::compute<std::int32_t>(src.view(), reference_only());
  ASSERT_EQ(t.width(), 4);
  ASSERT_EQ(t.height(), 3);
  EXPECT_EQ(t.at(0, 0), 0);
  EXPECT_EQ(t.at(3, 0), 0);
  EXPECT_EQ(t.at(0, 2), 0);
  EXPECT_EQ(t.at(1, 1), 1);
  EXPECT_EQ(t.at(3, 1), 6);
  EXPECT_EQ(t.at(2, 2), 12);
  EXPECT_EQ(t.at(3, 2), 21);
}

// Property: every box sum from the four corners equals the sum of the pixels inside the box.
TEST(IntegralReference, BoxSumEqualsSumOfPixelsOnEveryPlane) {
  harness::CaseRandom random(7);
  Image<std::uint32_t> src(37, 23, 3);
  for (int p = 0; p < 3; ++p)
    for (int y = 0; y < 23; ++y)
      for (int x = 0; x < 37; ++x) src.at(x, y, p) = static_cast<std::uint32_t>(random.integer(0, 1 << 20));
  const Image<std::int64_t> t = integral::compute<std::int64_t>(src.view(), reference_only());
  for (int trial = 0; trial < 300; ++trial) {
    const int p = static_cast<int>(random.integer(0, 2));
    const int x0 = static_cast<int>(random.integer(0, 37)), x1 = static_cast<int>(random.integer(x0, 37));
    const int y0 = static_cast<int>(random.integer(0, 23)), y1 = static_cast<int>(random.integer(y0, 23));
    std::int64_t brute = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) brute += src.at(x, y, p);
    ASSERT_EQ(integral::box_sum(t.view(), x0, y0, x1, y1, p), brute) << x0 << "," << y0 << "," << x1 << "," << y1;
  }
}

TEST(IntegralReference, FloatSumsAreExactForSmallIntegers) {
  Image<float> src(5, 4, 1, 1.0f);
  const Image<double> t = integral::compute<double>(src.view(), reference_only());
  EXPECT_EQ(t.at(5, 4), 20.0);
  EXPECT_EQ(integral::box_sum(t.view(), 1, 1, 4, 3), 6.0);
}

TEST(IntegralErrors, EmptyInputIsRefused) {
  Image<float> empty(0, 0);
  Image<double> table(1, 1);
  EXPECT_EQ(error_code_of([&] { integral::compute(empty.view(), table.view()); }), ErrorCode::invalid_argument);
}

TEST(IntegralErrors, MismatchedTableSizeIsRefused) {
  Image<float> src(10, 8);
  Image<double> wrong(10, 8);  // must be 11x9
  EXPECT_EQ(error_code_of([&] { integral::compute(src.view(), wrong.view()); }), ErrorCode::size_mismatch);
  Image<double> wrong_planes(11, 9, 2);
  EXPECT_EQ(error_code_of([&] { integral::compute(src.view(), wrong_planes.view()); }), ErrorCode::size_mismatch);
}

TEST(IntegralErrors, NonFiniteFloatInputIsRefusedInEveryBackend) {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Image<float> src(9, 7, 2, 0.5f);
    src.at(4, 5, 1) = bad;
    for (Backend b : all_backends) {
      ExecutionContext ctx;
      ctx.backend = b;
      ctx.allow_fallback = true;
      try {
        (void)integral::compute<double>(src.view(), ctx);
        ADD_FAILURE() << "non-finite input accepted by " << to_string(b);
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
        EXPECT_NE(std::string(e.what()).find("x=4, y=5, plane 1"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(IntegralErrors, IntegerOverflowIsRefusedNotWrapped) {
  Image<std::uint32_t> src(2, 1);
  src.at(0, 0) = 1u << 31;
  src.at(1, 0) = 1;
  EXPECT_EQ(error_code_of([&] { (void)integral::compute<std::int32_t>(src.view()); }), ErrorCode::overflow);
  // The same input in 64-bit sums is fine.
  EXPECT_EQ(integral::compute<std::int64_t>(src.view()).at(2, 1), (std::int64_t{1} << 31) + 1);

  // 8-bit input large enough that the bound alone cannot rule out overflow, but whose sum fits: accepted.
  Image<std::uint8_t> big(3000, 3000, 1, 0);
  big.at(2999, 2999) = 255;
  EXPECT_EQ(integral::compute<std::int32_t>(big.view()).at(3000, 3000), 255);
  // ... and saturated, whose sum (2.3e9) does not fit 32 bits: refused.
  Image<std::uint8_t> saturated(3000, 3000, 1, 255);
  EXPECT_EQ(error_code_of([&] { (void)integral::compute<std::int32_t>(saturated.view()); }), ErrorCode::overflow);
}

TEST(IntegralErrors, BoxOutsideTheTableIsRefused) {
  const Image<double> t = integral::compute<double>(Image<float>(4, 4, 1, 1.0f).view());
  EXPECT_EQ(error_code_of([&] { (void)integral::box_sum(t.view(), 0, 0, 5, 4); }), ErrorCode::invalid_argument);
  EXPECT_EQ(error_code_of([&] { (void)integral::box_sum(t.view(), 3, 0, 2, 4); }), ErrorCode::invalid_argument);
  EXPECT_EQ(error_code_of([&] { (void)integral::box_sum(t.view(), 0, 0, 1, 1, 1); }), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace weft
