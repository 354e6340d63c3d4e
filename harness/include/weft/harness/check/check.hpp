// Cross-checks: every fast backend against the reference on seeded random cases (`weft check`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "weft/kernels/backend.hpp"

namespace weft::harness {

struct CheckOptions {
  int cases = 100;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: every core; each case also reruns with another thread count, which must agree
};

// One line of the `weft check` table: how one backend of one hot path did over all cases.
struct CheckResult {
  HotPath hot_path = HotPath::integral;
  Backend backend = Backend::reference;
  bool usable = true;  // false: the backend cannot run here (skipped, reason in `failure`)
  int cases = 0;
  double max_abs_error = 0;  // over every compared value
  double max_rel_error = 0;
  std::string tolerance{};  // how close the backend must be, in words ("bit-exact", "|Δ| ≤ 4ε·|x|")
  bool passed = true;
  std::string failure{};  // the first failing case, reproducible from its description
};

// Checks one backend of one hot path; the reference itself is checked against properties instead.
CheckResult check(HotPath hot_path, Backend backend, const CheckOptions& options);

// Per hot path of hot_paths.def: check_<name>, the function that knows its cases and comparison
// (check/<name>_check.cpp).
#define WEFT_HOT_PATH(name, strict_fp) CheckResult check_##name(Backend backend, const CheckOptions& options);
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH

}  // namespace weft::harness
