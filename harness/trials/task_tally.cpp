// Tallying trials (task_tally.hpp).
#include "weft/harness/trials/task_tally.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace weft::harness {

void count_episode(TaskTally& tally, const std::vector<engine::StageVerdict>& stages, bool success, bool engine_says,
                   bool truth_says) {
  ++tally.total.trials;
  tally.total.successes += success ? 1 : 0;
  for (const engine::StageVerdict& v : stages) {
    Tally& t = tally.stages[v.stage];
    ++t.trials, t.successes += v.passed ? 1 : 0;
    if (!v.passed) ++tally.failures[v.stage][reason_kind(v.reason)];
  }
  if (engine_says && !truth_says) ++tally.engine_only;
  if (truth_says && !engine_says) ++tally.truth_only;
}

std::array<double, 2> wilson95(int successes, int trials) {
  if (trials <= 0) return {0.0, 1.0};
  const double z = 1.959963984540054, n = trials, p = successes / n;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string rate_text(const Tally& t) {
  char text[96];
  const auto ci = wilson95(t.successes, t.trials);
  std::snprintf(text, sizeof text, "%3d/%-3d %5.1f %%  [%5.1f, %5.1f] %%", t.successes, t.trials,
                t.trials ? 100.0 * t.successes / t.trials : 0.0, 100 * ci[0], 100 * ci[1]);
  return text;
}

std::string failures_text(const TaskTally& tally) {
  std::string out = "\nfailures (stage: reason, numbers as #):\n";
  for (const auto& [stage, reasons] : tally.failures) {
    for (const auto& [reason, count] : reasons)
      out += "  " + stage + ": " + reason + "  ×" + std::to_string(count) + "\n";
  }
  return out;
}

std::string reason_kind(const std::string& reason) {
  std::string kind;
  for (std::size_t i = 0; i < reason.size();) {
    const bool digit = std::isdigit(static_cast<unsigned char>(reason[i])) != 0;
    if (!digit) {
      kind += reason[i++];
      continue;
    }
    while (i < reason.size() && (std::isdigit(static_cast<unsigned char>(reason[i])) || reason[i] == '.')) ++i;
    kind += '#';
  }
  return kind;
}

}  // namespace weft::harness
