// Cross-check of Zhang-Suen thinning: bit-exact against the reference (every pixel and the iteration
// count) on random binary images of every kind thinning meets, at two thread counts each.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/harness/check/zhang_suen_cases.hpp"
#include "weft/kernels/zhang_suen.hpp"

namespace weft::harness {
namespace {

struct Outcome {
  Image<std::uint8_t> skeleton;
  int iterations = 0;
  std::optional<ErrorCode> error;
};

Outcome run(ConstImageView<std::uint8_t> binary, Backend backend, int threads) {
  const ExecutionContext ctx = check_context(backend, threads);
  Outcome outcome;
  outcome.error = error_of([&] {
    outcome.skeleton = Image<std::uint8_t>(binary.width, binary.height);
    outcome.iterations = zhang_suen::thin(binary, outcome.skeleton.view(), ctx);
  });
  return outcome;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  if (expected.iterations != actual.iterations) {
    fail(result, where + ": " + std::to_string(actual.iterations) + " iterations, reference " +
                     std::to_string(expected.iterations));
  }
  const Image<std::uint8_t>& e = expected.skeleton;
  for (int y = 0; y < e.height(); ++y) {
    for (int x = 0; x < e.width(); ++x) {
      const int a = actual.skeleton.at(x, y);
      if (a == e.at(x, y)) continue;
      result.max_abs_error = std::max(result.max_abs_error, std::abs(static_cast<double>(a - e.at(x, y))));
      fail(result, where + ": pixel (" + std::to_string(x) + "," + std::to_string(y) + ") = " + std::to_string(a) +
                       ", reference " + std::to_string(e.at(x, y)));
    }
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
  const BinaryCase input = random_binary_case(random, case_size(random, index));
  const std::string where = case_where(index, input.description);
  const Outcome expected = run(input.view, Backend::reference, 1);
  for (int threads : thread_counts(options, index)) {
    compare(expected, run(input.view, backend, threads), result, with_threads(where, threads));
  }
}

}  // namespace

CheckResult check_zhang_suen(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::zhang_suen, backend, options, "bit-exact (pixels and iteration count)", check_case);
}

}  // namespace weft::harness
