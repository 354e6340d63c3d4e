// Cross-check of normal-based edge detection: bit-exact against the reference (every pixel) on random depth
// sequences, at two thread counts each. Exactness is by construction (normal_edges.hpp: the same IEEE float
// operations in the same order everywhere), so a threshold tie falls the same way in every backend.
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/normal_edge_cases.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/normal_edges.hpp"

namespace weft::harness {
namespace {

struct Outcome {
  Image<std::uint8_t> edges;
  std::optional<ErrorCode> error;
};

Outcome run(const NormalEdgeCase& input, Backend backend, int threads) {
  const ExecutionContext ctx = check_context(backend, threads);
  Outcome outcome;
  outcome.error =
      error_of([&] { outcome.edges = normal_edges::detect(input.frames.view(), input.camera, input.params, ctx); });
  return outcome;
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  const Image<std::uint8_t>& e = expected.edges;
  for (int y = 0; y < e.height(); ++y)
    for (int x = 0; x < e.width(); ++x) {
      if (actual.edges.at(x, y) == e.at(x, y)) continue;
      result.max_abs_error = 255;
      fail(result, where + ": pixel (" + std::to_string(x) + "," + std::to_string(y) +
                       ") = " + std::to_string(actual.edges.at(x, y)) + ", reference " + std::to_string(e.at(x, y)));
    }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
  const NormalEdgeCase input = random_normal_edge_case(random, index);
  const std::string where = case_where(index, input.description);
  const Outcome expected = run(input, Backend::reference, 1);
  for (int threads : thread_counts(options, index))
    compare(expected, run(input, backend, threads), result, with_threads(where, threads));
}

}  // namespace

CheckResult check_normal_edges(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::normal_edges, backend, options, "bit-exact (every edge pixel)", check_case);
}

}  // namespace weft::harness
