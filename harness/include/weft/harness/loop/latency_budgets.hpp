// The latency budgets of the perception stages (bench_results/latency_budgets.json, compiled in): each
// stage's figure from the papers, where it is stated, and weft's goal.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace weft::harness {

struct LatencyBudget {
  std::string stage;  // weft's name of the stage, e.g. "finddd_dense_o13"
  std::string kind;   // "perception" (weft computes it) or "robot" (a motion the robot makes)
  std::string description;
  std::optional<double> paper_ms;  // the paper's figure (the upper end of a range); none when it gives none
  std::string paper_text;          // the figure as the paper states it
  std::string source;              // seed file and section or table
  std::optional<double> goal_ms;   // weft's target; none for robot motions
};

// Parses the budget file's JSON; weft::Error(bad_file) naming `origin` for anything malformed.
std::vector<LatencyBudget> parse_latency_budgets(const std::string& json_text, const std::string& origin);

// The budgets compiled into this binary from bench_results/latency_budgets.json.
std::vector<LatencyBudget> latency_budgets();
const char* latency_budgets_json();

}  // namespace weft::harness
