// The trials' shared JSON (trial_json.hpp).
#include "trial_json.hpp"

namespace weft::harness {

nlohmann::json tally_json(const Tally& t) { return {{"successes", t.successes}, {"trials", t.trials}}; }

nlohmann::json stages_json(const std::map<std::string, Tally>& stages) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, t] : stages) out[name] = tally_json(t);
  return out;
}

nlohmann::json task_tally_json(const TaskTally& s) {
  nlohmann::json failures = nlohmann::json::object();
  for (const auto& [stage, reasons] : s.failures) {
    for (const auto& [reason, count] : reasons) failures[stage][reason] = count;
  }
  const auto ci = wilson95(s.total.successes, s.total.trials);
  return {
      {"trials", s.total.trials},   {"successes", s.total.successes},
      {"wilson95", {ci[0], ci[1]}}, {"stages", stages_json(s.stages)},
      {"failures", failures},       {"disagreements", {{"engine_only", s.engine_only}, {"truth_only", s.truth_only}}}};
}

}  // namespace weft::harness
