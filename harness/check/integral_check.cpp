// Cross-check of integral images: bit-exact against the reference for every type pair, shape, stride and
// thread count, because every backend performs the reference's additions in the reference's order.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "check_support.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/harness/check/random_cases.hpp"
#include "weft/kernels/integral.hpp"

namespace weft::harness {
namespace {

constexpr std::size_t max_values_per_case = 6'000'000;  // keeps 500 cases within a minute on 2 cores

// Inputs that stress a summed-area table: cancellation, huge and tiny magnitudes, saturated integers.
template <class In>
In random_value(CaseRandom& random, int style) {
  if constexpr (std::is_floating_point_v<In>) {
    switch (style) {
      case 0: return static_cast<In>(random.uniform(-1.0, 1.0));
      case 1: return static_cast<In>(random.uniform(-3e38, 3e38));        // near FLT_MAX
      case 2: return static_cast<In>(random.uniform(-1.0, 1.0) * 1e-40);  // subnormal floats
      case 3: return static_cast<In>(random.uniform(-1.0, 1.0) * std::pow(10.0, random.integer(-30, 30)));
      default: return static_cast<In>(random.integer(0, 3));  // many exact ties
    }
  } else {
    const auto max = static_cast<std::int64_t>(std::numeric_limits<In>::max());
    switch (style) {
      case 0: return static_cast<In>(random.integer(0, max));
      case 1: return static_cast<In>(max);                                               // saturated
      case 2: return static_cast<In>(random.chance(0.05) ? random.integer(0, max) : 0);  // sparse
      case 3: return static_cast<In>(random.integer(0, 255));
      default: return static_cast<In>(random.integer(0, 1));  // binary image
    }
  }
}

template <class In>
struct CaseInput {
  Image<In> storage;  // may be larger than the view, to exercise strides
  ConstImageView<In> view;
  std::string description;
};

template <class In>
CaseInput<In> make_input(CaseRandom& random, int index) {
  const CaseSize size = case_size(random, index);
  const std::size_t pixels = static_cast<std::size_t>(size.width) * size.height;
  const double p = random.unit();
  int planes = p < 0.70 ? 1 : p < 0.85 ? static_cast<int>(random.integer(2, 4)) : p < 0.95 ? 13 : 41;
  while (planes > 1 && pixels * planes > max_values_per_case) planes = planes > 13 ? 13 : planes / 2;

  const int pad = random.chance(0.2) ? static_cast<int>(random.integer(1, 9)) : 0;
  CaseInput<In> input;
  input.storage = Image<In>(size.width + pad, size.height, planes);
  const int style = static_cast<int>(random.integer(0, 4));
  for (int pl = 0; pl < planes; ++pl) {
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width + pad; ++x) input.storage.at(x, y, pl) = random_value<In>(random, style);
    }
  }
  input.view = input.storage.view();
  input.view.width = size.width;  // a window that skips the padding columns
  input.description =
      describe_size(input.view) + (pad ? " stride+" + std::to_string(pad) : "") + " style " + std::to_string(style);
  return input;
}

template <class Sum>
bool same_bits(Sum a, Sum b) {
  if constexpr (std::is_same_v<Sum, double>)
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  else
    return a == b;
}

// Runs one backend; an exception is part of the outcome (an overflow must be refused by every backend).
template <class In, class Sum>
std::optional<Image<Sum>> run(ConstImageView<In> src, Backend backend, int threads, std::optional<ErrorCode>& error) {
  std::optional<Image<Sum>> table;
  error = error_of([&] { table = integral::compute<Sum>(src, check_context(backend, threads)); });
  return table;
}

template <class In, class Sum>
void compare(const Image<Sum>& expected, const Image<Sum>& actual, CheckResult& result, const std::string& where) {
  for (int p = 0; p < expected.planes(); ++p) {
    for (int y = 0; y < expected.height(); ++y) {
      for (int x = 0; x < expected.width(); ++x) {
        const Sum e = expected.at(x, y, p);
        const Sum a = actual.at(x, y, p);
        if (same_bits(e, a)) continue;
        const double abs_error = std::abs(static_cast<double>(a) - static_cast<double>(e));
        result.max_abs_error = std::max(result.max_abs_error, abs_error);
        if (e != Sum{0})
          result.max_rel_error = std::max(result.max_rel_error, abs_error / std::abs(static_cast<double>(e)));
        fail(result, where + ": table(" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(p) +
                         ") = " + std::to_string(a) + ", reference " + std::to_string(e));
      }
    }
  }
}

template <class In, class Sum>
void check_typed_case(Backend backend, const CheckOptions& options, int index, const char* types, CheckResult& result) {
  CaseRandom random(case_seed(options, index));
  const CaseInput<In> input = make_input<In>(random, index);
  const std::string where = case_where(index, std::string(types) + " " + input.description);

  std::optional<ErrorCode> reference_error;
  const auto expected = run<In, Sum>(input.view, Backend::reference, 1, reference_error);
  for (int threads : thread_counts(options, index)) {
    std::optional<ErrorCode> error;
    const auto actual = run<In, Sum>(input.view, backend, threads, error);
    if (!compare_error_outcome(reference_error, error, result, where)) return;
    if (expected && actual) compare<In, Sum>(*expected, *actual, result, with_threads(where, threads));
  }
}

using CaseFunction = void (*)(Backend, const CheckOptions&, int, const char*, CheckResult&);
struct TypePair {
  CaseFunction run;
  const char* name;
};
#define WEFT_TYPE_PAIR(In, Sum) TypePair{&check_typed_case<In, Sum>, #In "->" #Sum},
constexpr TypePair type_pairs[] = {WEFT_INTEGRAL_TYPE_PAIRS(WEFT_TYPE_PAIR)};
#undef WEFT_TYPE_PAIR

// Case i checks type pair i mod the number of pairs.
void check_case(Backend backend, const CheckOptions& options, int index, CheckResult& result) {
  constexpr int pair_count = sizeof(type_pairs) / sizeof(type_pairs[0]);
  const TypePair& pair = type_pairs[index % pair_count];
  pair.run(backend, options, index, pair.name, result);
}

}  // namespace

CheckResult check_integral(Backend backend, const CheckOptions& options) {
  return check_cases(HotPath::integral, backend, options, "bit-exact", check_case);
}

}  // namespace weft::harness
