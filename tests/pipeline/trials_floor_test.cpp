// Twenty fold-from-pile episodes with the loop's default forests keep each stage at or above a floor one
// episode under its measured rate (bench_results/trials_fold.md, "the floor test's episodes"): a change
// that makes these episodes' pick-up, recognition or unfolding worse fails here (issue 17, `make check`).
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "trials_runner.hpp"

namespace {

TEST(TrialsFloor, TwentyEpisodesKeepEachStageAboveItsMeasuredFloor) {
  // Seed 11: neither a reported seed (1, 7) nor the tuning seed (3).
  const weft::testing_cli::TrialsRun run =
      weft::testing_cli::run_trials("--task fold-from-pile --trials 20 --seed 11", "trials-floor");
  ASSERT_EQ(run.cli.exit_code, 0) << run.cli.output;
  const nlohmann::json& j = run.json;
  ASSERT_EQ(j["trials"].get<int>(), 20);
  // Measured since truth fails a pick-up that lifted two garments: pick-up 15 of 20, recognition 10 of 18,
  // unfolding 1 of 18. Unfolding's floor is its rate (one under would be none); spreading (2), folding and
  // the whole pipeline (0) have none: a floor of zero is a check that cannot fail.
  const std::map<std::string, int> floors{{"pick_up", 14}, {"recognition", 9}, {"unfolding", 1}};
  for (const auto& [stage, floor] : floors) {
    EXPECT_GE(j["stages"][stage]["successes"].get<int>(), floor) << stage << "\n" << run.cli.output;
  }
}

}  // namespace
