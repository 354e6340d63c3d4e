// `weft robot` end to end on a small pile: the loop runs to its verdict and spreads by contour analysis, each robot
// stage's simulated time is exactly the action durations its clock entries charged, a fault run reports what it
// injected and how the loop handled it, and the JSON and trace validate.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using weft::testing_cli::CliRun;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("weft-robot-cli-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

// The small, fixed run every test here shares: one garment, a coarse mesh, the small forests (the
// small_loop_forest fixture trains them). Seed 4: a garment the pick-up lifts and the loop carries through
// every stage (seeds 1, 2, 5 and 7 end at the pick-up since the cloth springs back to its flat pattern).
const std::string small = "robot --scene pile-1 --seed 4 --spacing 0.03 --train-instances 3";

struct RobotRun {
  CliRun cli;
  nlohmann::json json;
};

const RobotRun& clean_run() {
  static const RobotRun r = [] {
    const fs::path json = scratch("robot.json"), trace = scratch("robot-trace.json");
    RobotRun run{weft::testing_cli::run_weft(small + " --json " + json.string() + " --trace " + trace.string()), {}};
    if (run.cli.exit_code == 0 || run.cli.exit_code == 1) run.json = read_json(json);
    return run;
  }();
  return r;
}

// One test for the clean run: ctest runs every TEST in its own process, and the loop is the costly part.
TEST(RobotCli, RunsToAVerdictChargesEachStageItsDurationsAndTraces) {
  const RobotRun& r = clean_run();
  ASSERT_TRUE(r.cli.exit_code == 0 || r.cli.exit_code == 1) << r.cli.output;
  // Exit 0 only when the garment was folded; otherwise the verdict names the stage that failed.
  const nlohmann::json& robot = r.json["robot"];
  EXPECT_EQ(r.cli.exit_code, robot["folded"].get<bool>() ? 0 : 1) << r.cli.output;
  const std::string verdict = robot["verdict"];
  EXPECT_NE(r.cli.output.find("verdict: " + verdict), std::string::npos) << r.cli.output;
  if (!robot["folded"].get<bool>()) {
    EXPECT_EQ(verdict.rfind("failed at " + robot["failed_stage"].get<std::string>() + ": ", 0), 0u) << verdict;
  }
  // The stages ran in seed 002's order; recognition (judged by truth) follows pick-up.
  std::vector<std::string> order;
  for (const auto& s : robot["stages"]) order.push_back(s["stage"]);
  ASSERT_GE(order.size(), 3u) << robot["stages"].dump();
  EXPECT_EQ(order[0], "pick_up");
  EXPECT_EQ(order[1], "recognition");
  EXPECT_EQ(order[2], "unfolding");
  for (const char* text : {"pile_grasp_point", "arf_unfolding_view", "robot_whole_garment",
                           "hw_emul truth (not seen by the engine): the garment most on the folding area is a "}) {
    EXPECT_NE(r.cli.output.find(text), std::string::npos) << text << "\n" << r.cli.output;
  }
  EXPECT_GE(r.json["robot"]["pick_attempts"].get<int>(), 1);
  EXPECT_GE(r.json["robot"]["views"].get<int>(), 1);
  // Seed 002 §V: the laid garment's contour is analysed before each stroke and once after the last; at most
  // three strokes (§VII-B).
  const int strokes = r.json["robot"]["spreading_steps"].get<int>();
  EXPECT_LE(strokes, 3);
  EXPECT_NE(r.cli.output.find("spreading analysis 1: largest deformation"), std::string::npos) << r.cli.output;
  for (const auto& row : r.json["stages"]) {
    if (row["stage"] == "spreading_contour") {
      EXPECT_TRUE(row["implemented"].get<bool>()) << row.dump();
      EXPECT_EQ(row["samples"].get<int>(), strokes + 1) << row.dump();  // one look before each stroke, one after
    }
  }
  // Folding pose estimation runs (seed 002 §VI) and every fold it counts was confirmed by perception.
  EXPECT_NE(r.cli.output.find("folding pose: "), std::string::npos) << r.cli.output;
  const std::string confirmed = std::to_string(r.json["robot"]["folds"].get<int>()) + " of ";
  EXPECT_NE(r.cli.output.find("folding: " + confirmed), std::string::npos) << r.cli.output;
  EXPECT_EQ(r.cli.output.find("folding pose estimation ("), std::string::npos);  // no longer "not implemented"

  // Each robot stage's simulated time is exactly what its clock entries charged.
  std::map<std::string, double> charged;
  double total = 0;
  for (const auto& e : r.json["robot"]["clock_log"]) {
    charged[e["stage"].get<std::string>()] += e["duration_s"].get<double>();
    total += e["duration_s"].get<double>();
  }
  int robot_rows = 0;
  for (const auto& row : r.json["stages"]) {
    if (row["kind"] != "robot" || row["simulated_robot_s"].is_null()) continue;
    ++robot_rows;
    const std::string stage = row["stage"];
    const double expected = stage == "robot_whole_garment" ? total : charged[stage];
    EXPECT_NEAR(row["simulated_robot_s"].get<double>(), expected, 1e-9) << stage;
  }
  EXPECT_GE(robot_rows, 5);
  EXPECT_NEAR(r.json["robot"]["robot_total_s"].get<double>(), total, 1e-9);
  // Without faults no motion is cut short: each pick attempt is one whole 20 s grasp_from_pile.
  if (r.json["robot"]["motions_interrupted"].get<int>() == 0) {
    for (const auto& row : r.json["stages"]) {
      if (row["stage"] == "robot_grasp_from_pile") {
        EXPECT_NEAR(row["simulated_robot_s"].get<double>(), 20.0 * r.json["robot"]["pick_attempts"].get<int>(), 1e-9);
      }
    }
  }

  // The trace validates and has every robot stage the loop went through.
  const nlohmann::json trace = read_json(scratch("robot-trace.json"));
  ASSERT_TRUE(trace.contains("traceEvents") && trace["traceEvents"].is_array());
  std::map<std::string, int> names;
  for (const auto& e : trace["traceEvents"]) {
    for (const char* field : {"ph", "ts", "pid", "tid", "name"}) ASSERT_TRUE(e.contains(field)) << e.dump();
    ++names[e["name"].get<std::string>()];
  }
  for (const char* stage : {"robot_grasp_from_pile", "robot_two_grasp_points", "robot_place_flat"}) {
    EXPECT_GT(names[stage], 0) << stage;
  }
  EXPECT_EQ(names["robot_spreading_step"] > 0, strokes > 0);  // none when the first stroke has no length
}

TEST(RobotCli, AFaultRunReportsItsRetries) {
  const fs::path a = scratch("faults.json");
  const CliRun first = weft::testing_cli::run_weft(small + " --faults 0.2 --json " + a.string());
  ASSERT_TRUE(first.exit_code == 0 || first.exit_code == 1) << first.output;
  const nlohmann::json robot = read_json(a)["robot"];
  const auto& injected = robot["faults_injected"];
  EXPECT_GT(
      injected["dropped_frame"].get<int>() + injected["grasp_slip"].get<int>() + injected["ik_failure"].get<int>(), 0)
      << first.output;
  // Every dropped frame was captured again, and the report says so.
  EXPECT_EQ(robot["frames_dropped"].get<int>(), injected["dropped_frame"].get<int>());
  EXPECT_NE(first.output.find("faults injected:"), std::string::npos) << first.output;
  if (injected["dropped_frame"].get<int>() > 0) {
    EXPECT_NE(first.output.find("captured again"), std::string::npos);
  }
  if (injected["ik_failure"].get<int>() > 0) {
    EXPECT_GT(robot["motions_interrupted"].get<int>(), 0) << first.output;
  }
}

TEST(RobotCli, BadInputExitsTwo) {
  EXPECT_EQ(weft::testing_cli::run_weft("robot --scene pile-9").exit_code, 2);
  EXPECT_EQ(weft::testing_cli::run_weft("robot --faults 1.5").exit_code, 2);
}

}  // namespace
