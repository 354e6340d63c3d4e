// The harness commands end to end: weft compare on synthetic and real benchmark JSON, weft bench --cpus,
// weft profile, weft loop with its chart, and the traces they write.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

using weft::testing_cli::CliRun;

CliRun run(const std::string& arguments) { return weft::testing_cli::run_weft(arguments); }

fs::path scratch_dir() { return fs::temp_directory_path() / ("weft-harness-cli-" + std::to_string(getpid())); }

fs::path scratch(const std::string& name) {
  fs::create_directories(scratch_dir());
  return scratch_dir() / name;
}

class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_dir()); }
};
const auto* const remove_scratch = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

nlohmann::json read_json(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

void write_json(const fs::path& path, const nlohmann::json& json) { std::ofstream(path) << json.dump(1); }

// Plain Google Benchmark JSON as its own binaries write it: iterations and, after them, the aggregates.
nlohmann::json synthetic_run(std::uint64_t seed, const std::string& slowed = "", double factor = 1.0,
                             const std::string& renamed_from = "", const std::string& renamed_to = "") {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> noise(0.98, 1.02);
  nlohmann::json benchmarks = nlohmann::json::array();
  const std::vector<std::pair<std::string, double>> suite{
      {"BM_Sort/1024", 80000.0}, {"BM_Sort/65536", 9.1e6}, {"BM_Hash/4096", 2300.0}, {"BM_Copy/1048576", 310000.0}};
  for (const auto& [base_name, ns] : suite) {
    const std::string name = base_name == renamed_from ? renamed_to : base_name;
    for (int r = 0; r < 9; ++r) {
      const double t = ns * (name == slowed ? factor : 1.0) * noise(random);
      benchmarks.push_back({{"name", name},
                            {"run_name", name},
                            {"run_type", "iteration"},
                            {"repetitions", 9},
                            {"repetition_index", r},
                            {"iterations", 1000},
                            {"real_time", t},
                            {"cpu_time", t},
                            {"time_unit", "ns"}});
    }
    benchmarks.push_back({{"name", name + "_median"},
                          {"run_name", name},
                          {"run_type", "aggregate"},
                          {"aggregate_name", "median"},
                          {"real_time", ns},
                          {"cpu_time", ns},
                          {"time_unit", "ns"}});
  }
  return {{"context", {{"date", "synthetic"}, {"num_cpus", 2}}}, {"benchmarks", benchmarks}};
}

std::string verdict_of(const nlohmann::json& comparison, const std::string& name) {
  for (const auto& c : comparison["changes"]) {
    if (c["name"] == name) return c["verdict"];
  }
  return "not compared";
}

// Trace event format: every event has ph, ts, pid, tid and name; complete events ("X") have dur.
void expect_valid_trace(const fs::path& path) {
  const nlohmann::json trace = read_json(path);
  ASSERT_TRUE(trace.contains("traceEvents") && trace["traceEvents"].is_array());
  EXPECT_GT(trace["traceEvents"].size(), 1u);
  for (const auto& e : trace["traceEvents"]) {
    for (const char* field : {"ph", "ts", "pid", "tid", "name"}) ASSERT_TRUE(e.contains(field)) << e.dump();
    EXPECT_TRUE(e["ts"].is_number() && e["pid"].is_number_integer() && e["tid"].is_number_integer());
    if (e["ph"] == "X") {
      ASSERT_TRUE(e.contains("dur") && e["dur"].is_number()) << e.dump();
      EXPECT_GE(e["dur"].get<double>(), 0.0);
    }
  }
}

bool trace_has(const fs::path& path, const std::string& name) {
  const nlohmann::json trace = read_json(path);
  for (const auto& e : trace["traceEvents"]) {
    if (e["name"] == name) return true;
  }
  return false;
}

TEST(CompareCli, FlagsExactlyTheArtificiallySlowedBenchmark) {
  write_json(scratch("base.json"), synthetic_run(1));
  write_json(scratch("slow.json"), synthetic_run(2, "BM_Hash/4096", 1.25));
  const CliRun r = run("compare " + scratch("base.json").string() + " " + scratch("slow.json").string() + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto comparison = nlohmann::json::parse(r.output);
  EXPECT_EQ(comparison["changes"].size(), 4u);
  for (const auto& c : comparison["changes"]) {
    EXPECT_EQ(c["verdict"] == "SLOWER", c["name"] == "BM_Hash/4096") << c.dump();
  }
  EXPECT_TRUE(comparison["regressed"].get<bool>());
}

TEST(CompareCli, AnUnchangedRerunPasses) {
  write_json(scratch("base.json"), synthetic_run(1));
  write_json(scratch("rerun.json"), synthetic_run(3));
  const CliRun r = run("compare " + scratch("base.json").string() + " " + scratch("rerun.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("SLOWER"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no significant slowdown"), std::string::npos) << r.output;
}

TEST(CompareCli, ARenamedBenchmarkIsVanishedAndNewNotCompared) {
  write_json(scratch("base.json"), synthetic_run(1));
  write_json(scratch("renamed.json"),
             synthetic_run(2, "BM_Sort/fast/65536", 2.0, "BM_Sort/65536", "BM_Sort/fast/65536"));
  const CliRun r = run("compare " + scratch("base.json").string() + " " + scratch("renamed.json").string() + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto comparison = nlohmann::json::parse(r.output);
  EXPECT_EQ(comparison["vanished"], nlohmann::json::array({"BM_Sort/65536"}));
  EXPECT_EQ(comparison["appeared"], nlohmann::json::array({"BM_Sort/fast/65536"}));
  EXPECT_EQ(verdict_of(comparison, "BM_Sort/fast/65536"), "not compared");
  EXPECT_EQ(comparison["changes"].size(), 3u);
}

// A PNG starts with these eight bytes; gnuplot writing one means the chart was really drawn.
bool is_png(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<char, 8> magic{};
  file.read(magic.data(), magic.size());
  return file.gcount() == 8 && std::string(magic.data(), 8) == "\x89PNG\r\n\x1a\n";
}

TEST(CompareCli, ChartsTheChangesWithTheSlowdownMarked) {
  write_json(scratch("base.json"), synthetic_run(1));
  write_json(scratch("slow.json"), synthetic_run(2, "BM_Hash/4096", 1.25));
  const fs::path chart = scratch("changes.png");
  const CliRun r = run("compare " + scratch("base.json").string() + " " + scratch("slow.json").string() + " --chart " +
                       chart.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(is_png(chart)) << r.output;
  std::ifstream data(scratch("changes.dat"));
  const std::string text((std::istreambuf_iterator<char>(data)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("SLOWER \"BM_Hash/4096\""), std::string::npos) << text;
}

// weft-named benchmarks: a simd run 4× faster than its reference and 2× faster than its peer.
nlohmann::json weft_named_run() {
  nlohmann::json benchmarks = nlohmann::json::array();
  for (const auto& [name, ms] : std::vector<std::pair<std::string, double>>{{"integral/reference/64x64/threads:1", 4.0},
                                                                            {"integral/simd/64x64/threads:2", 1.0},
                                                                            {"integral/opencv/64x64/threads:2", 2.0}}) {
    for (int r = 0; r < 3; ++r) {
      benchmarks.push_back({{"name", name},
                            {"run_name", name},
                            {"run_type", "iteration"},
                            {"real_time", ms},
                            {"cpu_time", ms},
                            {"time_unit", "ms"}});
    }
  }
  return {{"benchmarks", benchmarks}};
}

TEST(BenchCli, SummarizeDrawsTheSpeedupChart) {
  write_json(scratch("weft.json"), weft_named_run());
  const fs::path chart = scratch("speedups.png");
  const CliRun r = run("bench --summarize " + scratch("weft.json").string() + " --chart " + chart.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4.00× | 2.00× opencv"), std::string::npos) << r.output;
  EXPECT_TRUE(is_png(chart)) << r.output;
}

TEST(BenchCli, AChartOfARunWithoutRatiosIsAClearError) {
  write_json(scratch("plain.json"), synthetic_run(1));
  const CliRun r =
      run("bench --summarize " + scratch("plain.json").string() + " --chart " + scratch("none.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no speed-up to chart"), std::string::npos) << r.output;
}

TEST(CompareCli, BadInputExitsTwo) {
  std::ofstream(scratch("corrupt.json")) << "{\"benchmarks\": [ {\"name\": ";
  write_json(scratch("base.json"), synthetic_run(1));
  const CliRun corrupt = run("compare " + scratch("base.json").string() + " " + scratch("corrupt.json").string());
  EXPECT_EQ(corrupt.exit_code, 2) << corrupt.output;
  EXPECT_NE(corrupt.output.find("not valid JSON"), std::string::npos) << corrupt.output;
  EXPECT_EQ(run("compare " + scratch("base.json").string() + " /nonexistent.json").exit_code, 2);
  const CliRun threshold =
      run("compare " + scratch("base.json").string() + " " + scratch("base.json").string() + " --threshold lots");
  EXPECT_EQ(threshold.exit_code, 2) << threshold.output;
}

// A real short `weft bench` run pinned to CPU 0: compared with itself it passes; with one benchmark's
// repetitions slowed beyond all of its originals, exactly that one is flagged.
TEST(CompareCli, RealBenchRunAgainstItselfAndASlowedCopy) {
  const fs::path real = scratch("real.json");
  const CliRun bench =
      run("bench integral --filter '(reference|simd)/640x480/planes:1/threads:1' --repetitions 9 "
          "--min-time 0.01 --cpus 0 --json " +
          real.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  nlohmann::json json = read_json(real);
  EXPECT_EQ(json["context"]["weft_cpus"], "0");
  const CliRun same = run("compare " + real.string() + " " + real.string());
  EXPECT_EQ(same.exit_code, 0) << same.output;

  // Each slowed repetition becomes t + 2·max(t): every one is slower than every original, whatever the noise
  // of this shared machine, so the test does not hang on the timing of the day.
  std::string slowed;
  double slowest = 0;
  for (const auto& entry : json["benchmarks"]) {
    if (entry["run_type"] != "iteration") continue;
    if (slowed.empty()) slowed = entry["run_name"];
    if (entry["run_name"] == slowed) slowest = std::max(slowest, entry["real_time"].get<double>());
  }
  for (auto& entry : json["benchmarks"]) {
    if (entry["run_type"] == "iteration" && entry["run_name"] == slowed) {
      entry["real_time"] = entry["real_time"].get<double>() + 2 * slowest;
    }
  }
  write_json(scratch("real-slowed.json"), json);
  const CliRun r = run("compare " + real.string() + " " + scratch("real-slowed.json").string() + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto comparison = nlohmann::json::parse(r.output);
  EXPECT_EQ(comparison["changes"].size(), 2u);
  for (const auto& c : comparison["changes"]) EXPECT_EQ(c["verdict"] == "SLOWER", c["name"] == slowed) << c.dump();
}

TEST(BenchCli, RejectsCpusThatDoNotExist) {
  const CliRun r = run("bench integral --cpus 4095");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_EQ(run("bench integral --cpus 1-0").exit_code, 2);
  EXPECT_EQ(run("bench integral --cpus zero").exit_code, 2);
}

TEST(ProfileCli, IntegralReportsThroughputAndBandwidthShareAndTraces) {
  const fs::path trace = scratch("profile-trace.json");
  const CliRun r = run("profile integral --seconds 0.5 --size 320x240 --trace " + trace.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"median", "p90", "Mpixel/s", "GB/s", "bandwidth share", "320x240", "cloD01158"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << " in\n" << r.output;
  }
  expect_valid_trace(trace);
  EXPECT_TRUE(trace_has(trace, "iteration"));
  EXPECT_TRUE(trace_has(trace, "weft profile"));
}

// Every profiled hot path runs on the real frame and its kernel calls show in the trace as "<hot path>/<backend>".
TEST(ProfileCli, EveryHotPathRunsAndTracesItsKernel) {
  for (const std::string hot_path : {"normals", "finddd", "zhang_suen"}) {
    const fs::path trace = scratch("profile-" + hot_path + ".json");
    const CliRun r = run("profile " + hot_path + " --seconds 0.2 --size 160x120 --trace " + trace.string());
    ASSERT_EQ(r.exit_code, 0) << hot_path << "\n" << r.output;
    EXPECT_NE(r.output.find("Mpixel/s"), std::string::npos) << r.output;
    expect_valid_trace(trace);
    EXPECT_TRUE(trace_has(trace, hot_path + "/simd") || trace_has(trace, hot_path + "/opencl") ||
                trace_has(trace, hot_path + "/reference"))
        << hot_path;
  }
}

// A small frame: a 100-tree dense traversal of 320×240 takes about a second on a contended 2-core machine.
TEST(ProfileCli, ArfRunsTheDenseTraversalOnTheChosenBackend) {
  const CliRun r = run("profile arf --backend simd --seconds 0.1 --size 64x48 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* text : {"arf (simd backend)", "64x48", "median", "Mpixel/s"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << " in\n" << r.output;
  }
}

TEST(ProfileCli, BadInputExitsTwo) {
  EXPECT_EQ(run("profile nothing --seconds 0.1").exit_code, 2);
  EXPECT_EQ(run("profile integral --size 0x5").exit_code, 2);
  EXPECT_EQ(run("profile integral --input /nonexistent.png --seconds 0.1").exit_code, 2);
}

TEST(ProfileCli, BandwidthMeasuresCopyAndTriad) {
  const CliRun r = run("profile --bandwidth");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("triad"), std::string::npos) << r.output;
}

TEST(LoopCli, PrintsTheBudgetTableWritesJsonChartAndAValidTrace) {
  const fs::path json_path = scratch("loop.json");
  const fs::path trace = scratch("loop-trace.json");
  fs::remove(scratch("loop.png"));
  const CliRun r = run("loop --scene clopema --repeats 2 --json " + json_path.string() + " --trace " + trace.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not implemented"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no simulated robot (weft robot)"), std::string::npos) << r.output;

  const auto json = read_json(json_path);
  int implemented = 0;
  std::set<std::string> implemented_names;
  for (const auto& s : json["stages"]) {
    if (!s["implemented"].get<bool>()) {
      EXPECT_TRUE(s["wall_ms_median"].is_null()) << s.dump();
      continue;
    }
    ++implemented;
    implemented_names.insert(s["stage"].get<std::string>());
    EXPECT_EQ(s["samples"], 4);  // two frames, two repeats
    EXPECT_GT(s["wall_ms_median"].get<double>(), 0.0);
  }
  EXPECT_GE(implemented, 4);
  for (const char* stage : {"depth_to_cloud", "finddd_dense_o13", "finddd_dense_o41"}) {
    EXPECT_EQ(implemented_names.count(stage), 1u) << stage;
  }

  std::ifstream png(scratch("loop.png"), std::ios::binary);
  std::array<char, 4> magic{};
  png.read(magic.data(), magic.size());
  EXPECT_EQ(std::string(magic.data() + 1, 3), "PNG");

  expect_valid_trace(trace);
  EXPECT_TRUE(trace_has(trace, "depth_to_cloud"));
  EXPECT_TRUE(trace_has(trace, "weft loop"));
  bool kernel = false;
  const nlohmann::json events = read_json(trace)["traceEvents"];
  for (const auto& e : events) kernel |= e.value("cat", "") == "kernel";
  EXPECT_TRUE(kernel) << "the integral dispatcher records a kernel scope";
}

TEST(LoopCli, UnknownSceneExitsTwo) { EXPECT_EQ(run("loop --scene nowhere").exit_code, 2); }

}  // namespace
