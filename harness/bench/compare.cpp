// Matching two benchmark runs by name and judging each change (compare.hpp).
#include "weft/harness/bench/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "weft/core/error.hpp"
#include "weft/harness/bench/mann_whitney.hpp"

namespace weft::harness {
namespace {

Verdict judge(const BenchmarkChange& c, const CompareOptions& options) {
  if (c.base_repetitions < options.min_repetitions || c.new_repetitions < options.min_repetitions) {
    return Verdict::too_few_repetitions;
  }
  if (c.p_value >= options.alpha) return Verdict::unchanged;
  if (c.change > options.threshold) return Verdict::slower;
  if (c.change < -options.threshold) return Verdict::faster;
  return Verdict::unchanged;
}

BenchmarkChange change_of(const BenchmarkSamples& base, const BenchmarkSamples& next, const CompareOptions& options) {
  BenchmarkChange c;
  c.name = next.name;
  c.base_median_ms = base.median_ms();
  c.new_median_ms = next.median_ms();
  c.change = c.base_median_ms > 0 ? (c.new_median_ms - c.base_median_ms) / c.base_median_ms : 0;
  c.p_value = mann_whitney_u(base.real_time_ms, next.real_time_ms).p_value;
  c.base_repetitions = static_cast<int>(base.real_time_ms.size());
  c.new_repetitions = static_cast<int>(next.real_time_ms.size());
  c.verdict = judge(c, options);
  return c;
}

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f%%", 100 * fraction);
  return text;
}

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::slower: return "SLOWER";
    case Verdict::faster: return "faster";
    case Verdict::unchanged: return "unchanged";
    case Verdict::too_few_repetitions: return "too few repetitions";
  }
  return "?";
}

bool Comparison::regressed() const {
  for (const auto& c : changes) {
    if (c.verdict == Verdict::slower) return true;
  }
  return false;
}

Comparison compare_benchmarks(const std::vector<BenchmarkSamples>& base, const std::vector<BenchmarkSamples>& next,
                              const CompareOptions& options) {
  std::map<std::string, const BenchmarkSamples*> base_by_name;
  for (const auto& b : base) base_by_name[b.name] = &b;
  Comparison comparison;
  for (const auto& n : next) {
    const auto found = base_by_name.find(n.name);
    if (found == base_by_name.end()) {
      comparison.appeared.push_back(n.name);
      continue;
    }
    comparison.changes.push_back(change_of(*found->second, n, options));
    base_by_name.erase(found);
  }
  for (const auto& b : base) {
    if (base_by_name.count(b.name) != 0) comparison.vanished.push_back(b.name);
  }
  return comparison;
}

double parse_threshold(const std::string& text) {
  const std::string number = !text.empty() && text.back() == '%' ? text.substr(0, text.size() - 1) : text;
  char* end = nullptr;
  const double value = std::strtod(number.c_str(), &end);
  require(!number.empty() && end == number.c_str() + number.size() && std::isfinite(value) && value >= 0,
          ErrorCode::invalid_argument, "threshold '" + text + "' is not a non-negative percentage such as 5%");
  return value / 100;
}

std::string format_comparison(const Comparison& comparison, const CompareOptions& options) {
  int width = 9;
  for (const auto& c : comparison.changes) width = std::max(width, static_cast<int>(c.name.size()));
  std::ostringstream out;
  char line[1024];
  std::snprintf(line, sizeof line, "%-*s %12s %12s %9s %9s  %s\n", width, "benchmark", "base ms", "new ms", "change",
                "p-value", "verdict");
  out << line;
  for (const auto& c : comparison.changes) {
    std::snprintf(line, sizeof line, "%-*s %12.4f %12.4f %9s %9.4f  %s\n", width, c.name.c_str(), c.base_median_ms,
                  c.new_median_ms, percent(c.change).c_str(), c.p_value, to_string(c.verdict));
    out << line;
  }
  for (const auto& name : comparison.vanished) out << "vanished: " << name << "\n";
  for (const auto& name : comparison.appeared) out << "new:      " << name << "\n";
  std::snprintf(line, sizeof line,
                "%s (a slowdown fails when its median grows by more than %.1f%% with p < %.3g over at least %d "
                "repetitions a side)\n",
                comparison.regressed() ? "REGRESSION" : "no significant slowdown", 100 * options.threshold,
                options.alpha, options.min_repetitions);
  out << line;
  return out.str();
}

std::string comparison_json(const Comparison& comparison, const CompareOptions& options) {
  nlohmann::json changes = nlohmann::json::array();
  for (const auto& c : comparison.changes) {
    changes.push_back({{"name", c.name},
                       {"base_median_ms", c.base_median_ms},
                       {"new_median_ms", c.new_median_ms},
                       {"change", c.change},
                       {"p_value", c.p_value},
                       {"base_repetitions", c.base_repetitions},
                       {"new_repetitions", c.new_repetitions},
                       {"verdict", to_string(c.verdict)}});
  }
  const nlohmann::json out = {
      {"threshold", options.threshold},      {"alpha", options.alpha}, {"min_repetitions", options.min_repetitions},
      {"regressed", comparison.regressed()}, {"changes", changes},     {"vanished", comparison.vanished},
      {"appeared", comparison.appeared}};
  return out.dump(2) + "\n";
}

}  // namespace weft::harness
