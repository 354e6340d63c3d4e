// The JSON every task of `weft trials` writes (harness-internal: nlohmann is the harness's private
// dependency): a tally's keys trials, successes, wilson95, stages, failures and disagreements, the run's
// options and times, and an episode's stage verdicts and events.
#pragma once

#include <nlohmann/json.hpp>

#include "weft/harness/trials/task_tally.hpp"
#include "weft/harness/trials/trial_run.hpp"

namespace weft::harness {

nlohmann::json tally_json(const Tally& t);                               // {successes, trials}
nlohmann::json stages_json(const std::map<std::string, Tally>& stages);  // {name: {successes, trials}}
// The tally's keys with the run's: task, seed, fault_rate and the time figures.
nlohmann::json run_json(const TaskTally& tally, const TrialOptions& options);
nlohmann::json verdicts_json(const std::vector<engine::StageVerdict>& stages);  // [{stage, passed, reason}]
nlohmann::json events_json(const std::vector<engine::RobotLoopEvent>& events);  // [{robot_s, what}]

}  // namespace weft::harness
