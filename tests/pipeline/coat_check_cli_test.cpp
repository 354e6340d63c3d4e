// `weft trials --task coat-check` end to end on 2 episodes (seed 004 §V-B, issue 21): the JSON contract,
// verdicts that follow their stages and truth, Table I beside ours, and bad input exiting 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "trials_runner.hpp"

namespace {

TEST(CoatCheckCli, KeepsTheTrialsContractAndJudgesHonestly) {
  const weft::testing_cli::TrialsRun two =
      weft::testing_cli::run_trials("--task coat-check --trials 2 --seed 4 --jobs 2", "coat-check-2");
  ASSERT_EQ(two.cli.exit_code, 0) << two.cli.output;
  const nlohmann::json& j = two.json;
  for (const char* key : {"task", "seed", "trials", "successes", "wilson95", "stages", "failures", "disagreements",
                          "robot_s_mean", "perception_share", "detection", "episodes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["task"], "coat-check");
  EXPECT_EQ(j["seed"].get<int>(), 4);  // its first episode fails (no viewpoint), its second holds the rim
  EXPECT_EQ(j["trials"].get<int>(), 2);
  ASSERT_EQ(j["episodes"].size(), 2u);
  int successes = 0;
  for (const auto& e : j["episodes"]) {
    const bool success = e["success"].get<bool>();
    EXPECT_EQ(success, e["engine_rim_held"].get<bool>() && e["truth_rim_held"].get<bool>()) << e.dump();
    EXPECT_EQ(e["truth_rim_held"].get<bool>(), e["truth"]["picked"].get<bool>() &&
                                                   e["truth"]["boundary_perceived"].get<bool>() &&
                                                   e["truth"]["rim_held"].get<bool>())
        << e.dump();
    successes += success ? 1 : 0;
    // The stages come in Table I's order and stop at the first that failed.
    const char* order[] = {"picked", "boundary_perceived", "boundary_regrasp"};
    ASSERT_FALSE(e["stages"].empty()) << e.dump();
    for (std::size_t k = 0; k < e["stages"].size(); ++k) {
      EXPECT_EQ(e["stages"][k]["stage"], order[k]) << e.dump();
      if (k + 1 < e["stages"].size()) {
        EXPECT_TRUE(e["stages"][k]["passed"].get<bool>()) << e.dump();
      }
    }
    if (success) {
      EXPECT_EQ(e["verdict"], "rim held");
      EXPECT_EQ(e["stages"].size(), 3u);
    } else if (!e["stages"].back()["passed"].get<bool>()) {
      EXPECT_EQ(e["verdict"], "failed at " + e["stages"].back()["stage"].get<std::string>() + ": " +
                                  e["stages"].back()["reason"].get<std::string>());
    }
    EXPECT_GT(e["robot_s"].get<double>(), 0);
    ASSERT_FALSE(e["events"].empty()) << e.dump();
    for (std::size_t k = 1; k < e["events"].size(); ++k)
      EXPECT_GE(e["events"][k]["robot_s"].get<double>(), e["events"][k - 1]["robot_s"].get<double>());
  }
  EXPECT_EQ(j["successes"].get<int>(), successes);
  EXPECT_EQ(j["stages"]["picked"]["trials"].get<int>(), 2);  // every episode is judged at the pick-up
  // Detection quality counts the held caps' polygons: on the rim and off it add up to those found.
  const nlohmann::json& q = j["detection"];
  EXPECT_LE(q["found"].get<int>(), q["held_caps"].get<int>());
  EXPECT_EQ(q["on_rim"].get<int>() + q["false_positives"].get<int>(), q["found"].get<int>());
  const double lo = j["wilson95"][0], hi = j["wilson95"][1];
  EXPECT_TRUE(lo <= successes / 2.0 && successes / 2.0 <= hi) << j["wilson95"];
  EXPECT_NE(two.cli.output.find("seed 004 Table I"), std::string::npos) << two.cli.output;
  EXPECT_NE(two.cli.output.find("66.7 %"), std::string::npos) << two.cli.output;
}

TEST(CoatCheckCli, BadInputExitsTwo) {
  EXPECT_EQ(weft::testing_cli::run_weft("trials --task coat-check --trials 0").exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("trials --task coat-check --trials 1 --faults 2").exit_code, 2);
  const auto chart = weft::testing_cli::run_weft("trials --task coat-check --trials 1 --chart /tmp/x.png");
  EXPECT_EQ(chart.exit_code, 2);
  EXPECT_NE(chart.output.find("--chart"), std::string::npos) << chart.output;
}

}  // namespace
