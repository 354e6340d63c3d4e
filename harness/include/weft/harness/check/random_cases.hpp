// Seeded random inputs for cross-checks and benchmarks: the same seed gives the same bits on every machine
// (no std:: distributions, whose output differs between standard libraries).
#pragma once

#include <cstdint>
#include <random>

#include "weft/core/image.hpp"

namespace weft::harness {

class CaseRandom {
 public:
  explicit CaseRandom(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t bits() { return engine_(); }
  // Uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(bits() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  // Uniform double in [0, 1).
  double unit() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

// An image size for case `index`: the awkward ones first (1×1, a single row or column, primes just past a
// vector width), then mostly small odd sizes, some medium and a few as large as a 1920×1080 frame.
struct CaseSize {
  int width;
  int height;
};
CaseSize case_size(CaseRandom& random, int index);

}  // namespace weft::harness
