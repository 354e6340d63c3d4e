// `weft trials` gives the same tally whether its episodes run one at a time or two at once (issue 17 part 0).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "trials_runner.hpp"

namespace {

// Everything but wall times, which a run's machine decides.
nlohmann::json outcomes(nlohmann::json j) {
  for (const char* key : {"wall_s", "episode_wall_s_mean", "perception_share"}) j.erase(key);
  for (auto& e : j["episodes"]) e.erase("perception_s"), e.erase("wall_s");
  return j;
}

TEST(TrialsThreads, TheTallyDoesNotDependOnTheThreadCount) {
  const weft::testing_cli::TrialsRun two = weft::testing_cli::run_two_trials("2");
  ASSERT_EQ(two.cli.exit_code, 0) << two.cli.output;
  const weft::testing_cli::TrialsRun one = weft::testing_cli::run_two_trials("1");
  ASSERT_EQ(one.cli.exit_code, 0) << one.cli.output;
  EXPECT_EQ(outcomes(one.json), outcomes(two.json));
}

}  // namespace
