// Cross-check of the ridge filter: every plane bit-exact against the reference, and the same non-maxima
// suppression and pruned points, on random height maps at two thread counts each.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/ridge_cases.hpp"
#include "weft/kernels/ridge.hpp"
#include "weft/kernels/ridge_points.hpp"

namespace weft::harness {
namespace {

struct Outcome {
  Image<float> maps;
  std::vector<ridge::RidgePoint> points;
  Image<std::uint8_t> ridges;
  std::optional<ErrorCode> error;
};

Outcome run(const HeightCase& input, Backend backend, int threads) {
  const ExecutionContext ctx = check_context(backend, threads);
  Outcome outcome;
  outcome.error = error_of([&] {
    outcome.maps = ridge::filter(input.view, ridge::Params{input.sigmas, input.pyramid_levels}, ctx);
    outcome.ridges = ridge::suppress_non_maxima(outcome.maps.view());
    outcome.points = ridge::prune(outcome.maps.view(), outcome.ridges.view());
  });
  return outcome;
}

const char* plane_name(int plane) {
  static const char* names[] = {"response", "normal_x", "normal_y", "sigma"};
  return names[plane];
}

void compare_maps(const Image<float>& e, const Image<float>& a, CheckResult& result, const std::string& where) {
  for (int p = 0; p < ridge::plane_count; ++p) {
    for (int y = 0; y < e.height(); ++y) {
      for (int x = 0; x < e.width(); ++x) {
        const float ev = e.at(x, y, p), av = a.at(x, y, p);
        if (std::memcmp(&ev, &av, sizeof(float)) == 0) continue;
        const double diff = std::fabs(static_cast<double>(av) - ev);
        result.max_abs_error = std::max(result.max_abs_error, diff);
        if (ev != 0) result.max_rel_error = std::max(result.max_rel_error, diff / std::fabs(ev));
        fail(result, where + ": " + plane_name(p) + " (" + std::to_string(x) + "," + std::to_string(y) +
                         ") = " + std::to_string(av) + ", reference " + std::to_string(ev));
      }
    }
  }
}

bool same_points(const std::vector<ridge::RidgePoint>& a, const std::vector<ridge::RidgePoint>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const ridge::RidgePoint& p, const ridge::RidgePoint& q) {
    return p.x == q.x && p.y == q.y && p.response == q.response && p.sigma == q.sigma;
  });
}

void compare(const Outcome& expected, const Outcome& actual, CheckResult& result, const std::string& where) {
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  if (expected.error) return;
  compare_maps(expected.maps, actual.maps, result, where);
  if (!(expected.ridges == actual.ridges)) fail(result, where + ": non-maxima suppression differs from the reference");
  if (!same_points(expected.points, actual.points)) {
    fail(result, where + ": " + std::to_string(actual.points.size()) + " pruned points, reference " +
                     std::to_string(expected.points.size()) + " (or they differ)");
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
  const HeightCase input = random_height_case(random, case_size(random, index));
  const std::string where = case_where(index, input.description);
  const Outcome expected = run(input, Backend::reference, 1);
  for (int threads : thread_counts(options, index)) {
    compare(expected, run(input, backend, threads), result, with_threads(where, threads));
  }
}

}  // namespace

CheckResult check_ridge(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::ridge, backend, options,
                     "bit-exact (response, normal, sigma planes; identical NMS and pruned points)", check_case);
}

}  // namespace weft::harness
