// The two-sided Mann-Whitney U test that `weft compare` applies to two sets of benchmark repetitions.
#pragma once

#include <vector>

namespace weft::harness {

struct MannWhitneyResult {
  double u_first = 0;   // U of the first sample: pairs (x, y) with x > y, ties counted one half
  double u_second = 0;  // U of the second sample; u_first + u_second = n1·n2
  double z = 0;         // standard score of max(U1, U2), continuity-corrected, tie-corrected
  double p_value = 1;   // two-sided, from the normal approximation; 1 when every value is tied
};

// Ranks both samples together (tied values share their mean rank), U1 = R1 − n1(n1+1)/2, and approximates
// U's null distribution by a normal with mean n1·n2/2 and variance
//   n1·n2/12 · ((n+1) − Σ(t³ − t) / (n(n−1)))      (t: size of each group of ties, n = n1 + n2),
// with a continuity correction of ½ — the asymptotic test that SciPy's mannwhitneyu computes and Google
// Benchmark's compare.py relies on. Both samples must be non-empty (weft::Error otherwise). The
// approximation is poor for tiny samples; callers decide how many repetitions they trust (compare.hpp).
MannWhitneyResult mann_whitney_u(const std::vector<double>& first, const std::vector<double>& second);

}  // namespace weft::harness
