// Cross-check of ICP's correspondence step: the chosen grid point and the closest point bit-exact against
// the reference, distances within 2 ulp (bit-exact where sqrt is correctly rounded), at two thread counts.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/icp_cases.hpp"
#include "weft/kernels/icp.hpp"

namespace weft::harness {
namespace {

// Distances may differ by this many units in the last place (kernels/include/weft/kernels/icp.hpp).
constexpr float distance_ulps = 2;

struct Outcome {
  icp::Correspondences c;
  std::optional<ErrorCode> error;
};

Outcome run(const IcpCase& input, Backend backend, int threads) {
  const ExecutionContext ctx = check_context(backend, threads);
  Outcome outcome;
  outcome.error = error_of([&] { icp::correspond(input.field, input.source, input.transform, outcome.c, ctx); });
  return outcome;
}

bool same_float(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  const icp::Correspondences& e = expected.c;
  const icp::Correspondences& a = actual.c;
  if (a.grid_point.size() != e.grid_point.size()) return fail(result, where + ": wrong number of correspondences");
  for (std::size_t j = 0; j < e.grid_point.size(); ++j) {
    const std::string at = where + ": vertex " + std::to_string(j);
    if (a.grid_point[j] != e.grid_point[j]) {
      fail(result, at + " chose grid point " + std::to_string(a.grid_point[j]) + ", reference " +
                       std::to_string(e.grid_point[j]));
    }
    for (int k = 0; k < 3; ++k) {
      if (!same_float(a.closest[j][k], e.closest[j][k])) fail(result, at + ": closest point differs");
    }
    const float de = e.distance_m[j], da = a.distance_m[j];
    if (same_float(da, de)) continue;
    const double error = std::abs(static_cast<double>(da) - de);
    result.max_abs_error = std::max(result.max_abs_error, error);
    if (de > 0) result.max_rel_error = std::max(result.max_rel_error, error / de);
    const float bound = distance_ulps * (std::nextafter(de, INFINITY) - de);
    if (!(error <= bound)) fail(result, at + ": distance " + std::to_string(da) + ", reference " + std::to_string(de));
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
  const IcpCase input = random_icp_case(random, index);
  const std::string where = case_where(index, input.description);
  const Outcome expected = run(input, Backend::reference, 1);
  for (int threads : thread_counts(options, index)) {
    compare(expected, run(input, backend, threads), result, with_threads(where, threads));
  }
}

}  // namespace

CheckResult check_icp(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::icp, backend, options, "grid point and closest point bit-exact, distance <= 2 ulp",
                     check_case);
}

}  // namespace weft::harness
