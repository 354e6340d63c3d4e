// `weft trials` end to end on 2 episodes: the JSON contract, verdicts that agree with their own stages and
// truth, and bad input exiting 2 (trials_threads_test.cpp checks the tally against the thread count).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "trials_runner.hpp"

namespace {

using weft::testing_cli::CliRun;

TEST(TrialsCli, KeepsTheContractAndJudgesHonestly) {
  const weft::testing_cli::TrialsRun two = weft::testing_cli::run_two_trials("2");
  ASSERT_EQ(two.cli.exit_code, 0) << two.cli.output;  // 0: the trials ran, whatever their outcomes
  const nlohmann::json& j = two.json;
  for (const char* key : {"task", "seed", "trials", "successes", "wilson95", "stages", "by_type", "failures",
                          "disagreements", "robot_s_mean", "perception_share"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["task"], "fold-from-pile");
  EXPECT_EQ(j["trials"].get<int>(), 2);
  ASSERT_EQ(j["episodes"].size(), 2u);
  EXPECT_EQ(j["episodes"][0]["type"], "towel");  // round-robin over towel, shorts, tshirt
  EXPECT_EQ(j["episodes"][1]["type"], "shorts");
  int successes = 0;
  for (const auto& e : j["episodes"]) {
    // A success needs the engine's check and truth to agree; a failure names its first failed stage, and so
    // does a success that got past a stage which fell short.
    const bool success = e["success"].get<bool>();
    EXPECT_EQ(success, e["engine_folded"].get<bool>() && e["truth_folded"].get<bool>()) << e.dump();
    EXPECT_EQ(e["truth_folded"].get<bool>() && !e["truth"]["folded"].get<bool>(), false) << e.dump();
    successes += success ? 1 : 0;
    const std::string verdict = e["verdict"];
    std::string first;
    for (const auto& s : e["stages"]) {
      if (success && (s["stage"] == "pick_up" || s["stage"] == "recognition" || s["stage"] == "folding")) {
        EXPECT_TRUE(s["passed"].get<bool>()) << e.dump();
      }
      if (first.empty() && !s["passed"].get<bool>())
        first = s["stage"].get<std::string>() + (success ? " fell short: " : ": ") + s["reason"].get<std::string>();
    }
    if (success) {
      EXPECT_EQ(verdict, first.empty() ? "folded" : "folded (" + first + ")") << e.dump();
    } else {
      EXPECT_EQ(verdict, "failed at " + first) << e.dump();
    }
    EXPECT_GT(e["robot_s"].get<double>(), 0);
    // The loop's log: the first event is the pile's look, and the times never go back.
    ASSERT_FALSE(e["events"].empty()) << e.dump();
    EXPECT_EQ(e["events"][0]["what"].get<std::string>().rfind("pile:", 0), 0u) << e["events"][0].dump();
    for (std::size_t k = 1; k < e["events"].size(); ++k)
      EXPECT_GE(e["events"][k]["robot_s"].get<double>(), e["events"][k - 1]["robot_s"].get<double>());
    // Truth beside the log: a garment picked up was held by some grasp, each near a named landmark.
    if (e["stages"][0]["passed"].get<bool>()) {
      EXPECT_FALSE(e["truth_grasps"].empty()) << e.dump();
    }
    for (const auto& g : e["truth_grasps"]) {
      EXPECT_FALSE(g["landmark"].get<std::string>().empty()) << g.dump();
      EXPECT_TRUE(g["distance_m"].get<double>() >= 0 && g["distance_m"].get<double>() < 2) << g.dump();
    }
  }
  EXPECT_EQ(j["successes"].get<int>(), successes);
  const double lo = j["wilson95"][0], hi = j["wilson95"][1];
  EXPECT_TRUE(lo <= successes / 2.0 && successes / 2.0 <= hi) << j["wilson95"];
  // Every episode is picked up or fails there: pick_up's trials are all the episodes.
  EXPECT_EQ(j["stages"]["pick_up"]["trials"].get<int>(), 2);
  EXPECT_NE(two.cli.output.find("seed 002 Table III"), std::string::npos) << two.cli.output;
  EXPECT_NE(two.cli.output.find("76/96"), std::string::npos);
}

TEST(TrialsCli, BadInputExitsTwoNamingIt) {
  const CliRun task = weft::testing_cli::run_weft("trials --task fold-a-sock --trials 1");
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_NE(task.output.find("fold-a-sock"), std::string::npos) << task.output;
  EXPECT_EQ(weft::testing_cli::run_weft("trials --types cap --trials 1").exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("trials --types sock --trials 1").exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("trials --trials 0").exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("trials --faults 2").exit_code, 2);
}

}  // namespace
