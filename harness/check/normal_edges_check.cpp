// Cross-check of normal-based edge detection: bit-exact against the reference (every pixel) on random depth
// sequences, at two thread counts each. Exactness is by construction (normal_edges.hpp: the same IEEE float
// operations in the same order everywhere), so a threshold tie falls the same way in every backend.
#include <optional>
#include <string>

#include "weft/core/error.hpp"
#include "weft/harness/check.hpp"
#include "weft/harness/normal_edge_cases.hpp"
#include "weft/harness/random_cases.hpp"
#include "weft/kernels/normal_edges.hpp"

namespace weft::harness {
namespace {

struct Outcome {
  Image<std::uint8_t> edges;
  std::optional<ErrorCode> error;
};

Outcome run(const NormalEdgeCase& input, Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  Outcome outcome;
  try {
    outcome.edges = normal_edges::detect(input.frames.view(), input.camera, input.params, ctx);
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
  const Image<std::uint8_t>& e = expected.edges;
  for (int y = 0; y < e.height(); ++y)
    for (int x = 0; x < e.width(); ++x) {
      if (actual.edges.at(x, y) == e.at(x, y)) continue;
      result.max_abs_error = 255;
      if (result.passed) {
        result.passed = false;
        result.failure = where + ": pixel (" + std::to_string(x) + "," + std::to_string(y) + ") = " +
                         std::to_string(actual.edges.at(x, y)) + ", reference " + std::to_string(e.at(x, y));
      }
    }
}

}  // namespace

CheckResult check_normal_edges(Backend backend, const CheckOptions& options) {
  CheckResult result;
  result.hot_path = HotPath::normal_edges;
  result.backend = backend;
  result.tolerance = "bit-exact (every edge pixel)";
  for (int index = 0; index < options.cases; ++index) {
    CaseRandom random(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index));
    const NormalEdgeCase input = random_normal_edge_case(random, index);
    const std::string where = "case " + std::to_string(index) + " (" + input.description + ")";
    const Outcome expected = run(input, Backend::reference, 1);
    for (int threads : {options.threads, 1 + index % 3})
      compare(expected, run(input, backend, threads), result, where + " threads " + std::to_string(threads));
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
