// Cross-check of ICP's correspondence step: the chosen grid point and the closest point bit-exact against
// the reference, distances within 2 ulp (bit-exact where sqrt is correctly rounded), at two thread counts.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "weft/core/error.hpp"
#include "weft/harness/check.hpp"
#include "weft/harness/icp_cases.hpp"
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
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  Outcome outcome;
  try {
    icp::correspond(input.field, input.source, input.transform, outcome.c, ctx);
  } catch (const Error& e) {
    outcome.error = e.code();
  }
  return outcome;
}

bool same_float(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

void fail(CheckResult& result, const std::string& message) {
  if (result.passed) result.failure = message;
  result.passed = false;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (expected.error != actual.error) return fail(result, where + ": error outcome differs from the reference");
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

}  // namespace

CheckResult check_icp(Backend backend, const CheckOptions& options) {
  CheckResult result;
  result.hot_path = HotPath::icp;
  result.backend = backend;
  result.tolerance = "grid point and closest point bit-exact, distance <= 2 ulp";
  for (int index = 0; index < options.cases; ++index) {
    CaseRandom random(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index));
    const IcpCase input = random_icp_case(random, index);
    const std::string where = "case " + std::to_string(index) + " (" + input.description + ")";
    const Outcome expected = run(input, Backend::reference, 1);
    for (int threads : {options.threads, 1 + index % 3}) {
      compare(expected, run(input, backend, threads), result, where + " threads " + std::to_string(threads));
    }
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
