// Cross-check of Zhang-Suen thinning: bit-exact against the reference (every pixel and the iteration
// count) on random binary images of every kind thinning meets, at two thread counts each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "weft/core/error.hpp"
#include "weft/harness/check.hpp"
#include "weft/harness/random_cases.hpp"
#include "weft/harness/zhang_suen_cases.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::harness {
namespace {

struct Outcome {
  Image<std::uint8_t> skeleton;
  int iterations = 0;
  std::optional<ErrorCode> error;
};

Outcome run(ConstImageView<std::uint8_t> binary, Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  Outcome outcome;
  try {
    outcome.skeleton = Image<std::uint8_t>(binary.width, binary.height);
    outcome.iterations = zhang_suen::thin(binary, outcome.skeleton.view(), ctx);
  } catch (const Error& e) {
    outcome.error = e.code();
  }
  return outcome;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (expected.error != actual.error) {
    result.passed = false;
    if (result.failure.empty()) result.failure = where + ": error outcome differs from the reference";
    return;
  }
  if (expected.iterations != actual.iterations && result.passed) {
    result.passed = false;
    result.failure = where + ": " + std::to_string(actual.iterations) + " iterations, reference " +
                     std::to_string(expected.iterations);
  }
  const Image<std::uint8_t>& e = expected.skeleton;
  for (int y = 0; y < e.height(); ++y) {
    for (int x = 0; x < e.width(); ++x) {
      const int a = actual.skeleton.at(x, y);
      if (a == e.at(x, y)) continue;
      result.max_abs_error = std::max(result.max_abs_error, std::abs(static_cast<double>(a - e.at(x, y))));
      if (result.passed) {
        result.passed = false;
        result.failure = where + ": pixel (" + std::to_string(x) + "," + std::to_string(y) + ") = " +
                         std::to_string(a) + ", reference " + std::to_string(e.at(x, y));
      }
    }
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index));
  const BinaryCase input = random_binary_case(random, case_size(random, index));
  const std::string where = "case " + std::to_string(index) + " (" + input.description + ")";
  const Outcome expected = run(input.view, Backend::reference, 1);
  // The same backend at two thread counts: the result must not depend on how the rows were shared.
  for (int threads : {options.threads, 1 + index % 3}) {
    compare(expected, run(input.view, backend, threads), result, where + " threads " + std::to_string(threads));
  }
}

}  // namespace

CheckResult check_zhang_suen(Backend backend, const CheckOptions& options) {
  CheckResult result;
  result.hot_path = HotPath::zhang_suen;
  result.backend = backend;
  result.tolerance = "bit-exact (pixels and iteration count)";
  for (int index = 0; index < options.cases; ++index) {
    check_case(backend, options, index, result);
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
