// `weft bench --instructions` end to end: callgrind counts each benchmark's timed loop, and the counts are
// the same on every run (the point of the mode). Label slow: each benchmark is a valgrind run of ~10 s.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& arguments, std::string& output) {
  const weft::testing_cli::CliRun r = weft::testing_cli::run_weft(arguments);
  output += r.output;
  return r.exit_code;
}

std::map<std::string, double> counts(const std::string& filter, const fs::path& out) {
  std::string output;
  EXPECT_EQ(run("bench integral --instructions --filter '" + filter + "' --json " + out.string(), output), 0) << output;
  std::ifstream file(out);
  const nlohmann::json json = nlohmann::json::parse(file);
  std::map<std::string, double> by_name;
  for (const auto& b : json["benchmarks"]) {
    EXPECT_EQ(b["iterations"], 1) << b.dump();
    by_name[b["name"]] = b["instructions_per_iteration"];
  }
  return by_name;
}

TEST(BenchInstructions, CountsEachTimedLoopAndRepeatsExactly) {
  const fs::path out = fs::temp_directory_path() / ("weft-instructions-" + std::to_string(getpid()) + ".json");
  const auto first = counts("(reference|simd)/640x480/planes:1/threads:1", out);
  ASSERT_EQ(first.size(), 2u);
  const double reference = first.at("integral/reference/640x480/planes:1/threads:1/real_time");
  const double simd = first.at("integral/simd/640x480/planes:1/threads:1/real_time");
  // 640×480 pixels: a scalar prefix sum costs a few instructions per pixel, and far fewer than 100.
  EXPECT_GT(reference, 2 * 307200.0);
  EXPECT_LT(reference, 100 * 307200.0);
  EXPECT_GT(simd, 0.0);
  EXPECT_LT(simd, reference);
  const auto again = counts("reference/640x480/planes:1/threads:1", out);
  EXPECT_EQ(again.at("integral/reference/640x480/planes:1/threads:1/real_time"), reference);
  fs::remove(out);
}

}  // namespace
