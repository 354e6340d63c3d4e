// The (input, sum) type pairs integral images support; every backend instantiates exactly these.
#pragma once

#include <cstdint>

#define WEFT_INTEGRAL_TYPE_PAIRS(X) \
  X(float, double)                  \
  X(std::uint8_t, double)           \
  X(std::uint8_t, std::int32_t)     \
  X(std::uint8_t, std::int64_t)     \
  X(std::uint32_t, double)          \
  X(std::uint32_t, std::int32_t)    \
  X(std::uint32_t, std::int64_t)
