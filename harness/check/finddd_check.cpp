// Cross-check of FINDDD: bit-exact against the reference (values and validity mask, NaN = NaN) for dense
// frames, boxes and point lists, at two thread counts, and the compact (uint8) output of the dense frames
// and boxes likewise. Exact because votes are quantized integers, sums are
// integer integral images and the final float operations are the same IEEE operations in every backend.
#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <string>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/finddd_cases.hpp"
#include "weft/kernels/finddd.hpp"

namespace weft::harness {
namespace {

enum class Mode { dense, box, points };

struct Query {
  Mode mode = Mode::dense;
  finddd::PixelBox box;
  std::vector<finddd::PixelPoint> points;
};

// The values of one call, flattened: descriptors pixel by pixel (or point by point), then the mask, then
// (dense and box) the compact output's values and mask.
struct Outcome {
  std::vector<float> values;
  std::vector<std::uint8_t> valid;
  std::vector<std::uint8_t> compact;
  std::optional<ErrorCode> error;
};

Query random_query(CaseRandom& random, int index, const Image<float>& normals) {
  Query q;
  q.mode = index % 4 == 2 ? Mode::box : index % 4 == 3 ? Mode::points : Mode::dense;
  const int w = normals.width(), h = normals.height();
  const int x0 = static_cast<int>(random.integer(0, w - 1)), y0 = static_cast<int>(random.integer(0, h - 1));
  q.box = {x0, y0, static_cast<int>(random.integer(x0 + 1, w)), static_cast<int>(random.integer(y0 + 1, h))};
  const int count = static_cast<int>(random.integer(1, 40));
  for (int k = 0; k < count; ++k) {
    q.points.push_back({static_cast<int>(random.integer(0, w - 1)), static_cast<int>(random.integer(0, h - 1))});
  }
  return q;
}

Outcome flatten(const finddd::DescriptorImage& d) {
  Outcome o;
  for (int y = 0; y < d.valid.height(); ++y) {
    for (int x = 0; x < d.valid.width(); ++x) {
      for (int p = 0; p < d.descriptors.planes(); ++p) o.values.push_back(d.descriptors.at(x, y, p));
      o.valid.push_back(d.valid.at(x, y));
    }
  }
  return o;
}

void append_compact(const finddd::CompactDescriptorImage& d, Outcome& o) {
  for (int y = 0; y < d.valid.height(); ++y) {
    for (int x = 0; x < d.valid.width(); ++x) {
      for (int p = 0; p < d.descriptors.planes(); ++p) o.compact.push_back(d.descriptors.at(x, y, p));
      o.compact.push_back(d.valid.at(x, y));
    }
  }
}

// The outcome of a call that returns; a weft::Error propagates.
Outcome outcome_of(const FindddCase& c, const Query& q, const ExecutionContext& ctx) {
  switch (q.mode) {
    case Mode::dense: {
      Outcome o = flatten(finddd::compute_dense(c.normals.view(), c.params, ctx));
      append_compact(finddd::compute_dense_compact(c.normals.view(), c.params, ctx), o);
      return o;
    }
    case Mode::box: {
      Outcome o = flatten(finddd::compute_in_box(c.normals.view(), q.box, c.params, ctx));
      append_compact(finddd::compute_in_box_compact(c.normals.view(), q.box, c.params, ctx), o);
      return o;
    }
    case Mode::points: {
      finddd::PointDescriptors p = finddd::compute_at_points(c.normals.view(), q.points, c.params, ctx);
      return {std::move(p.values), std::move(p.valid), {}, std::nullopt};
    }
  }
  return {};
}

// A call that throws leaves no values, only its error.
Outcome run(const FindddCase& c, const Query& q, Backend backend, int threads) {
  Outcome o;
  const std::optional<ErrorCode> error = error_of([&] { o = outcome_of(c, q, check_context(backend, threads)); });
  if (error) o.error = error;
  return o;
}

bool same_value(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

void compare(const Outcome& expected, const Outcome& actual, int length, CheckResult& result,
             const std::string& where) {
  const auto fail_here = [&](const std::string& why) { fail(result, where + ": " + why); };
  if (!compare_error_outcome(expected.error, actual.error, result, where)) return;
  if (expected.values.size() != actual.values.size() || expected.valid != actual.valid) {
    return fail_here("validity mask differs from the reference");
  }
  if (expected.compact != actual.compact) {
    const auto [e, a] =
        std::mismatch(expected.compact.begin(), expected.compact.end(), actual.compact.begin(), actual.compact.end());
    const std::size_t at = static_cast<std::size_t>(e - expected.compact.begin());
    return fail_here("compact output differs from the reference at pixel " + std::to_string(at / (length + 1)) +
                     " entry " + std::to_string(at % (length + 1)) + " (entry " + std::to_string(length) +
                     " is the mask)" +
                     (a == actual.compact.end() || e == expected.compact.end()
                          ? std::string(", sizes differ")
                          : ": " + std::to_string(*a) + " vs " + std::to_string(*e)));
  }
  for (std::size_t i = 0; i < expected.values.size(); ++i) {
    const float e = expected.values[i], a = actual.values[i];
    if (same_value(e, a)) continue;
    const double abs_error = std::isnan(e) || std::isnan(a) ? INFINITY : std::abs(double(a) - double(e));
    result.max_abs_error = std::max(result.max_abs_error, abs_error);
    if (e != 0) result.max_rel_error = std::max(result.max_rel_error, abs_error / std::abs(double(e)));
    fail_here("pixel " + std::to_string(i / length) + " value " + std::to_string(i % length) + " = " +
              std::to_string(a) + ", reference " + std::to_string(e));
  }
}

void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  CaseRandom random(case_seed(options, index) + 0xF1DDDULL);
  const FindddCase c = random_finddd_case(random, index);
  const Query q = random_query(random, index, c.normals);
  const char* mode = q.mode == Mode::dense ? "dense" : q.mode == Mode::box ? "box" : "points";
  const std::string where = case_where(index, c.description + ", " + mode);
  const Outcome expected = run(c, q, Backend::reference, 1);
  for (int threads : thread_counts(options, index)) {
    compare(expected, run(c, q, backend, threads), c.params.descriptor_length(), result, with_threads(where, threads));
  }
}

}  // namespace

CheckResult check_finddd(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::finddd, backend, options, "bit-exact, f32 + u8", check_case);
}

}  // namespace weft::harness
