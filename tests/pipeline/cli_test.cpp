// The weft CLI as a user runs it: output, exit codes (0 ok, 1 failed, 2 bad usage or input), JSON.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

using weft::testing_cli::CliRun;

CliRun run(const std::string& arguments, const std::string& environment = "") {
  return weft::testing_cli::run_weft(arguments, environment);
}

TEST(Cli, BackendsListsAllThreeWithSimdTargetAndDevice) {
  const CliRun r = run("backends");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("integral     reference  yes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("integral     simd       yes     avx"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("integral     opencl"), std::string::npos) << r.output;
}

TEST(Cli, BackendsJsonIsMachineReadable) {
  const CliRun r = run("backends --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  ASSERT_TRUE(json.is_array());
  EXPECT_EQ(json.size() % 3, 0u);  // every hot path × reference, simd, opencl
  EXPECT_EQ(json[0]["hot_path"], "integral");
  EXPECT_EQ(json[0]["backend"], "reference");
  EXPECT_EQ(json[1]["backend"], "simd");
  EXPECT_EQ(json[2]["backend"], "opencl");
}

TEST(Cli, CheckPassesAndPrintsTheTable) {
  const CliRun r = run("check integral --backend all --cases 12 --seed 3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bit-exact"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("simd"), std::string::npos);
  EXPECT_EQ(r.output.find("FAIL"), std::string::npos) << r.output;
}

TEST(Cli, CheckJsonReportsEveryBackend) {
  const CliRun r = run("check integral --cases 4 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  ASSERT_EQ(json.size(), 2u);
  for (const auto& row : json) EXPECT_EQ(row["cases"], 4);
}

TEST(Cli, BadUsageExitsWithTwo) {
  EXPECT_EQ(run("check fourier").exit_code, 2);
  EXPECT_EQ(run("check integral --backend cuda").exit_code, 2);
  EXPECT_EQ(run("check integral --cases -3").exit_code, 2);
  EXPECT_EQ(run("no-such-command").exit_code, 2);
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST(Cli, BadEnvironmentIsNamed) {
  const CliRun r = run("check integral --cases 2", "WEFT_SIMD_TARGET=neon");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("neon"), std::string::npos) << r.output;
}

TEST(Cli, WithoutOpenCLTheBackendIsReportedAndForcingItFails) {
  const std::string no_opencl = "OCL_ICD_VENDORS=/nonexistent-weft-vendors";
  const CliRun list = run("backends", no_opencl);
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_NE(list.output.find("integral     opencl     no"), std::string::npos) << list.output;
  const CliRun forced = run("check integral --backend opencl --cases 2", no_opencl);
  EXPECT_EQ(forced.exit_code, 2) << forced.output;  // a backend asked for by name must run
  EXPECT_NE(forced.output.find("skipped"), std::string::npos) << forced.output;
  const CliRun all = run("check integral --backend all --cases 2", no_opencl);
  EXPECT_EQ(all.exit_code, 0) << all.output;  // "all" means all that can run here; the rest is listed
  EXPECT_NE(all.output.find("skipped"), std::string::npos) << all.output;
}

}  // namespace
