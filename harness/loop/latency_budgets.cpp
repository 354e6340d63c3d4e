// Reading the latency-budget file (latency_budgets.hpp).
#include "weft/harness/loop/latency_budgets.hpp"

#include <nlohmann/json.hpp>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

std::optional<double> optional_ms(const nlohmann::json& entry, const char* key) {
  if (!entry.contains(key) || entry[key].is_null()) return std::nullopt;
  return entry[key].get<double>();
}

}  // namespace

std::vector<LatencyBudget> parse_latency_budgets(const std::string& json_text, const std::string& origin) {
  const nlohmann::json json = nlohmann::json::parse(json_text, nullptr, false);
  require(json.is_object() && json.contains("stages") && json["stages"].is_array(), ErrorCode::bad_file,
          origin + ": not a latency-budget file (no \"stages\" array)");
  std::vector<LatencyBudget> budgets;
  try {
    for (const auto& entry : json["stages"]) {
      budgets.push_back({entry.at("stage").get<std::string>(), entry.at("kind").get<std::string>(),
                         entry.at("description").get<std::string>(), optional_ms(entry, "paper_ms"),
                         entry.at("paper_text").get<std::string>(), entry.at("source").get<std::string>(),
                         optional_ms(entry, "goal_ms")});
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::bad_file, origin + ": a stage entry is malformed (" + e.what() + ")");
  }
  return budgets;
}

std::vector<LatencyBudget> latency_budgets() {
  return parse_latency_budgets(latency_budgets_json(), "bench_results/latency_budgets.json");
}

}  // namespace weft::harness
