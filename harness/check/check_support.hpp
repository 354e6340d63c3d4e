// What every `weft check` case shares (integral_check.cpp, finddd_check.cpp, ...): its seeded random stream,
// the context a backend runs in, the two thread counts, and CheckResult's first-failure bookkeeping, in which
// an error is part of the outcome that must match the reference.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "weft/core/error.hpp"
#include "weft/harness/check/check.hpp"
#include "weft/kernels/backend.hpp"

namespace weft::harness {

// The seed of case `index`'s CaseRandom: a failing case reproduces from (--seed, its index) alone.
std::uint64_t case_seed(const CheckOptions& options, int index);

// The prefix of every failure message of case `index`: "case 7 (<description>)".
std::string case_where(int index, const std::string& description);

// The thread counts each case runs a backend at, the requested one and 1 + index % 3: the result must not
// depend on how the work was shared.
std::array<int, 2> thread_counts(const CheckOptions& options, int index);

// `where` and the thread count of the run being compared.
std::string with_threads(const std::string& where, int threads);

// The context of one checked run: exactly `backend` (never a fallback) on `threads` threads.
ExecutionContext check_context(Backend backend, int threads);

// Marks the result failed; the first message is kept, since `weft check` reports the first failing case.
void fail(CheckResult& result, const std::string& message);

// A backend must refuse exactly the inputs the reference refuses, with the same ErrorCode. Returns whether
// the outcomes agree; where they do not, records the failure at `where`.
bool compare_error_outcome(const std::optional<ErrorCode>& expected, const std::optional<ErrorCode>& actual,
                           CheckResult& result, const std::string& where);

// Runs `body`; the code of the weft::Error it throws, if it throws one.
template <class Body>
std::optional<ErrorCode> error_of(Body&& body) {
  try {
    std::forward<Body>(body)();
  } catch (const Error& e) {
    return e.code();
  }
  return std::nullopt;
}

// The result of `options.cases` cases of one backend, each checked by
// `check_case(backend, options, index, result)`, with `tolerance` stated in words.
template <class CheckCase>
CheckResult check_cases(HotPath hot_path, Backend backend, const CheckOptions& options, std::string tolerance,
                        CheckCase&& check_case) {
  CheckResult result;
  result.hot_path = hot_path;
  result.backend = backend;
  result.tolerance = std::move(tolerance);
  for (int index = 0; index < options.cases; ++index) {
    check_case(backend, options, index, result);
    ++result.cases;
  }
  return result;
}

}  // namespace weft::harness
