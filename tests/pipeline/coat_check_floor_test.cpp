// Fifty coat-check episodes (seed 004 §V-B) keep each stage of Table I and the whole sequence at or above
// a floor under its measured rate: a change that makes picking, perceiving or regrasping worse fails here.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "trials_runner.hpp"

namespace {

TEST(CoatCheckFloor, FiftyEpisodesKeepEachStageAboveItsMeasuredFloor) {
  // Seed 11: neither the reported seed (1) nor the tuning seeds (2, 3).
  const weft::testing_cli::TrialsRun run =
      weft::testing_cli::run_trials("--task coat-check --trials 50 --seed 11", "coat-check-floor");
  ASSERT_EQ(run.cli.exit_code, 0) << run.cli.output;
  const nlohmann::json& j = run.json;
  ASSERT_EQ(j["trials"].get<int>(), 50);
  // Measured on this seed at 1236c69 (bench_results/trials_coat_check.md): picked 49/50, perceived 30/49,
  // regrasped 19/30, whole 19/50; each floor 3 under, as a platform's rounding may turn an episode or two.
  const std::map<std::string, int> floors{{"picked", 46}, {"boundary_perceived", 27}, {"boundary_regrasp", 16}};
  for (const auto& [stage, floor] : floors) {
    EXPECT_GE(j["stages"][stage]["successes"].get<int>(), floor) << stage << "\n" << run.cli.output;
  }
  EXPECT_GE(j["successes"].get<int>(), 16) << run.cli.output;
}

}  // namespace
