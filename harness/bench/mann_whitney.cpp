// Mann-Whitney U with mid-ranks for ties and the normal approximation (see mann_whitney.hpp).
#include "weft/harness/bench/mann_whitney.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

struct Ranked {
  double rank_sum_first = 0;  // R1: the sum of the first sample's ranks
  double tie_term = 0;        // Σ(t³ − t) over groups of tied values
};

// Ranks 1..n over both samples; a group of t equal values all get the mean of the ranks they span.
Ranked rank(const std::vector<double>& first, const std::vector<double>& second) {
  std::vector<std::pair<double, bool>> values;  // (value, is it from the first sample)
  for (double v : first) values.emplace_back(v, true);
  for (double v : second) values.emplace_back(v, false);
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Ranked ranked;
  for (std::size_t begin = 0; begin < values.size();) {
    std::size_t end = begin;
    while (end < values.size() && values[end].first == values[begin].first) ++end;
    const double t = static_cast<double>(end - begin);
    const double mean_rank = 0.5 * static_cast<double>(begin + 1 + end);  // mean of begin+1 .. end
    for (std::size_t i = begin; i < end; ++i) {
      if (values[i].second) ranked.rank_sum_first += mean_rank;
    }
    ranked.tie_term += t * t * t - t;
    begin = end;
  }
  return ranked;
}

}  // namespace

MannWhitneyResult mann_whitney_u(const std::vector<double>& first, const std::vector<double>& second) {
  require(!first.empty() && !second.empty(), ErrorCode::invalid_argument,
          "Mann-Whitney U test needs at least one value in each sample");
  const double n1 = static_cast<double>(first.size());
  const double n2 = static_cast<double>(second.size());
  const double n = n1 + n2;
  const Ranked ranked = rank(first, second);

  MannWhitneyResult result;
  result.u_first = ranked.rank_sum_first - n1 * (n1 + 1) / 2;
  result.u_second = n1 * n2 - result.u_first;
  const double mean = n1 * n2 / 2;
  const double variance = n1 * n2 / 12 * ((n + 1) - ranked.tie_term / (n * (n - 1)));
  if (variance <= 0) return result;  // every value tied: no evidence either way, p = 1
  result.z = (std::max(result.u_first, result.u_second) - mean - 0.5) / std::sqrt(variance);
  // Two-sided tail of the standard normal: 2·(1 − Φ(z)) = erfc(z/√2).
  result.p_value = std::clamp(std::erfc(result.z / std::sqrt(2.0)), 0.0, 1.0);
  return result;
}

}  // namespace weft::harness
