// Cross-check of FINDDD: bit-exact against the reference (values and validity mask, NaN = NaN) for dense
// frames, boxes and point lists, at two thread counts, and the compact (uint8) output of the dense frames
// and boxes likewise. Exact because votes are quantized integers, sums are
// integer integral images and the final float operations are the same IEEE operations in every backend.
#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <string>

#include "weft/core/error.hpp"
#include "weft/harness/check.hpp"
#include "weft/harness/finddd_cases.hpp"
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

Outcome run(const FindddCase& c, const Query& q, Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  try {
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
  } catch (const Error& e) {
    Outcome failed;
    failed.error = e.code();
    return failed;
  }
  return {};
}

bool same_value(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

void compare(const Outcome& expected, const Outcome& actual, int length, CheckResult& result,
             const std::string& where) {
  const auto fail = [&](const std::string& why) {
    if (result.passed) result.failure = where + ": " + why;
    result.passed = false;
  };
  if (expected.error != actual.error) return fail("error outcome differs from the reference");
  if (expected.values.size() != actual.values.size() || expected.valid != actual.valid) {
    return fail("validity mask differs from the reference");
  }
  if (expected.compact != actual.compact) {
    const auto [e, a] = std::mismatch(expected.compact.begin(), expected.compact.end(), actual.compact.begin(),
                                      actual.compact.end());
    const std::size_t at = static_cast<std::size_t>(e - expected.compact.begin());
    return fail("compact output differs from the reference at pixel " + std::to_string(at / (length + 1)) +
                " entry " + std::to_string(at % (length + 1)) + " (entry " + std::to_string(length) + " is the mask)" +
                (a == actual.compact.end() || e == expected.compact.end() ? std::string(", sizes differ")
                                           : ": " + std::to_string(*a) + " vs " + std::to_string(*e)));
  }
  for (std::size_t i = 0; i < expected.values.size(); ++i) {
    const float e = expected.values[i], a = actual.values[i];
    if (same_value(e, a)) continue;
    const double abs_error = std::isnan(e) || std::isnan(a) ? INFINITY : std::abs(double(a) - double(e));
    result.max_abs_error = std::max(result.max_abs_error, abs_error);
    if (e != 0) result.max_rel_error = std::max(result.max_rel_error, abs_error / std::abs(double(e)));
    fail("pixel " + std::to_string(i / length) + " value " + std::to_string(i % length) + " = " +
         std::to_string(a) + ", reference " + std::to_string(e));
  }
}

}  // namespace

CheckResult check_finddd(Backend backend, const CheckOptions& options) {
  CheckResult result;
  result.hot_path = HotPath::finddd;
  result.backend = backend;
  result.tolerance = "bit-exact, f32 + u8";
  for (int index = 0; index < options.cases; ++index) {
    CaseRandom random(options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index) + 0xF1DDDULL);
    const FindddCase c = random_finddd_case(random, index);
    const Query q = random_query(random, index, c.normals);
    const char* mode = q.mode == Mode::dense ? "dense" : q.mode == Mode::box ? "box" : "points";
    const std::string where = "case " + std::to_string(index) + " (" + c.description + ", " + mode + ")";
    const Outcome expected = run(c, q, Backend::reference, 1);
    // The same backend at two thread counts: sharing the rows differently must not change a bit.
    for (int threads : {options.threads, 1 + index % 3}) {
      compare(expected, run(c, q, backend, threads), c.params.descriptor_length(), result,
              where + " threads " + std::to_string(threads));
    }
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
