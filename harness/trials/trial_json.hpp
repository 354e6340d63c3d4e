// The JSON every task of `weft trials` writes (harness-internal: nlohmann is the harness's private
// dependency): a tally's keys trials, successes, wilson95, stages, failures and disagreements.
#pragma once

#include <nlohmann/json.hpp>

#include "weft/harness/trials/task_tally.hpp"

namespace weft::harness {

nlohmann::json tally_json(const Tally& t);                               // {successes, trials}
nlohmann::json stages_json(const std::map<std::string, Tally>& stages);  // {name: {successes, trials}}
nlohmann::json task_tally_json(const TaskTally& tally);

}  // namespace weft::harness
