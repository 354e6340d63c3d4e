// The pieces every `weft check` case shares (check_support.hpp).
#include "check_support.hpp"

namespace weft::harness {

std::uint64_t case_seed(const CheckOptions& options, int index) {
  return options.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index);
}

std::string case_where(int index, const std::string& description) {
  return "case " + std::to_string(index) + " (" + description + ")";
}

std::array<int, 2> thread_counts(const CheckOptions& options, int index) { return {options.threads, 1 + index % 3}; }

std::string with_threads(const std::string& where, int threads) {
  return where + " threads " + std::to_string(threads);
}

ExecutionContext check_context(Backend backend, int threads) {
  ExecutionContext ctx;
  ctx.backend = backend;
  ctx.threads = threads;
  return ctx;
}

void fail(CheckResult& result, const std::string& message) {
  if (result.passed) result.failure = message;
  result.passed = false;
}

bool compare_error_outcome(const std::optional<ErrorCode>& expected, const std::optional<ErrorCode>& actual,
                           CheckResult& result, const std::string& where) {
  if (expected == actual) return true;
  fail(result, where + ": error outcome differs from the reference");
  return false;
}

}  // namespace weft::harness
