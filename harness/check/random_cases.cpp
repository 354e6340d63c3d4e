// Case sizes shared by every hot path's checker.
#include "weft/harness/check/random_cases.hpp"

#include <array>

namespace weft::harness {

CaseSize case_size(CaseRandom& random, int index) {
  static constexpr std::array<CaseSize, 10> awkward{
      {{1, 1}, {1, 17}, {17, 1}, {2, 2}, {7, 3}, {31, 33}, {67, 5}, {641, 479}, {640, 480}, {1920, 1080}}};
  if (index < static_cast<int>(awkward.size())) return awkward[index];
  const double pick = random.unit();
  if (pick < 0.70) return {static_cast<int>(random.integer(1, 80)), static_cast<int>(random.integer(1, 80))};
  if (pick < 0.97) return {static_cast<int>(random.integer(81, 700)), static_cast<int>(random.integer(1, 500))};
  return {static_cast<int>(random.integer(700, 1920)), static_cast<int>(random.integer(500, 1080))};
}

}  // namespace weft::harness
