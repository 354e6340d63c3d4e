// The trials' shared JSON (trial_json.hpp).
#include "trial_json.hpp"

namespace weft::harness {

nlohmann::json tally_json(const Tally& t) { return {{"successes", t.successes}, {"trials", t.trials}}; }

nlohmann::json stages_json(const std::map<std::string, Tally>& stages) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, t] : stages) out[name] = tally_json(t);
  return out;
}

namespace {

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

}  // namespace

nlohmann::json run_json(const TaskTally& tally, const TrialOptions& options) {
  nlohmann::json json = task_tally_json(tally);
  json.update(nlohmann::json{{"task", options.task},
                             {"seed", options.seed},
                             {"robot_s_mean", tally.robot_s_mean},
                             {"perception_share", tally.perception_share},
                             {"fault_rate", options.fault_rate},
                             {"wall_s", tally.wall_s},
                             {"episode_wall_s_mean", tally.episode_wall_s_mean}});
  return json;
}

nlohmann::json verdicts_json(const std::vector<engine::StageVerdict>& stages) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : stages) out.push_back({{"stage", v.stage}, {"passed", v.passed}, {"reason", v.reason}});
  return out;
}

nlohmann::json events_json(const std::vector<engine::RobotLoopEvent>& events) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : events) out.push_back({{"robot_s", e.robot_time_s}, {"what", e.what}});
  return out;
}

}  // namespace weft::harness
