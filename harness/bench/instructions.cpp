// Instruction counts with callgrind, one child process per benchmark (instructions.hpp).
#include "weft/harness/bench/instructions.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/harness/bench/bench.hpp"
#include "weft/harness/bench/bench_results.hpp"
#include "weft/harness/common/progress.hpp"

namespace weft::harness {
namespace {

namespace fs = std::filesystem;

// The benchmark's name as a regex matching only itself.
std::string exact_regex(const std::string& name) {
  std::string regex = "^";
  for (char c : name) {
    if (std::string(".[]{}()*+?^$|\\").find(c) != std::string::npos) regex += '\\';
    regex += c;
  }
  return regex + "$";
}

// Runs argv with stdout and stderr into `log`; returns the exit status (127: could not start).
int run_child(const std::vector<std::string>& args, const fs::path& log, const fs::path& no_opencl) {
  const pid_t pid = fork();
  require(pid >= 0, ErrorCode::backend_unavailable, "cannot fork a callgrind run");
  if (pid == 0) {
    std::FILE* out = std::freopen(log.c_str(), "w", stdout);
    if (out == nullptr || dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(127);
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    setenv("OCL_ICD_VENDORS", no_opencl.c_str(), 1);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The instruction count of a callgrind dump (its "totals:" line) if the dump ends a timed loop, i.e. its
// trigger was --dump-before=...FinishKeepRunning; 0 for the other dumps (set-up, program exit).
double timed_loop_instructions(const fs::path& dump) {
  std::ifstream file(dump);
  bool timed_loop = false;
  for (std::string line; std::getline(file, line);) {
    if (line.rfind("desc: Trigger:", 0) == 0)
      timed_loop =
          line.find("--dump-before=") != std::string::npos && line.find("FinishKeepRunning") != std::string::npos;
    if (line.rfind("totals:", 0) == 0) return timed_loop ? std::strtod(line.c_str() + 7, nullptr) : 0;
  }
  throw Error(ErrorCode::bad_file, dump.string() + ": callgrind dump without a totals line");
}

std::int64_t reported_iterations(const fs::path& json_path) {
  std::ifstream file(json_path);
  require(file.good(), ErrorCode::bad_file, json_path.string() + ": the benchmark wrote no JSON");
  const nlohmann::json json = nlohmann::json::parse(file, nullptr, false);
  require(json.is_object() && json.contains("benchmarks"), ErrorCode::bad_file,
          json_path.string() + ": not Google Benchmark JSON");
  std::int64_t iterations = 0;
  for (const auto& entry : json["benchmarks"]) {
    if (entry.value("run_type", "iteration") == "iteration") iterations += entry.value("iterations", 0);
  }
  return iterations;
}

InstructionCount count_one(const std::string& name, const std::string& binary, const fs::path& dir) {
  const trace::Scope scope("callgrind", "bench");
  const fs::path out = dir / "callgrind.out";
  const fs::path json = dir / "benchmark.json";
  const int status =
      run_child({"valgrind", "--tool=callgrind", "--callgrind-out-file=" + out.string(),
                 "--dump-after=*StartKeepRunning*", "--dump-before=*FinishKeepRunning*", binary,
                 "--benchmark_filter=" + exact_regex(name), "--benchmark_min_time=1e-9", "--benchmark_repetitions=1",
                 "--benchmark_out=" + json.string(), "--benchmark_out_format=json"},
                dir / "log.txt", dir / "no-opencl");
  require(status != 127, ErrorCode::backend_unavailable, "cannot run valgrind (is it installed?) or " + binary);
  require(status == 0, ErrorCode::backend_unavailable,
          "callgrind run of " + name + " failed with status " + std::to_string(status) + "; see " +
              (dir / "log.txt").string());
  double instructions = 0;
  for (int dump = 1; fs::exists(out.string() + "." + std::to_string(dump)); ++dump) {
    instructions += timed_loop_instructions(out.string() + "." + std::to_string(dump));
  }
  InstructionCount count{name, 0, reported_iterations(json), {}};
  require(count.iterations > 0 && instructions > 0, ErrorCode::bad_file,
          "callgrind run of " + name + " recorded no timed loop");
  count.per_iteration = instructions / static_cast<double>(count.iterations);
  return count;
}

}  // namespace

std::vector<InstructionCount> count_instructions(const std::string& filter, const std::string& benchmarks_binary) {
  require(access(benchmarks_binary.c_str(), X_OK) == 0, ErrorCode::backend_unavailable,
          benchmarks_binary + " is not an executable benchmark binary");
  const std::vector<std::string> names = list_benchmarks(filter);
  require(!names.empty(), ErrorCode::invalid_argument, "no benchmark matches " + filter);
  char pattern[] = "/tmp/weft-callgrind-XXXXXX";
  require(mkdtemp(pattern) != nullptr, ErrorCode::bad_file, "cannot create a temporary folder in /tmp");
  const fs::path root = pattern;
  Progress progress("weft bench --instructions", names.size());
  std::vector<InstructionCount> counts;
  for (std::size_t i = 0; i < names.size(); ++i) {
    progress.update(i, names[i]);
    if (parse_benchmark_name(names[i]).who == "opencl") {
      counts.push_back({names[i], 0, 0, "OpenCL is not counted under callgrind"});
      continue;
    }
    const fs::path dir = root / std::to_string(i);
    fs::create_directories(dir / "no-opencl");
    counts.push_back(count_one(names[i], benchmarks_binary, dir));
  }
  fs::remove_all(root);
  return counts;
}

std::string format_instruction_counts(const std::vector<InstructionCount>& counts) {
  std::map<std::string, double> reference;  // hot_path/shape -> instructions
  for (const auto& c : counts) {
    const BenchmarkName n = parse_benchmark_name(c.name);
    if (n.valid && n.who == "reference" && c.skipped.empty()) reference[n.hot_path + "/" + n.shape] = c.per_iteration;
  }
  int width = 9;
  for (const auto& c : counts) width = std::max(width, static_cast<int>(c.name.size()));
  std::ostringstream out;
  char line[1024];
  std::snprintf(line, sizeof line, "%-*s %18s %12s\n", width, "benchmark", "instructions/iter", "× reference");
  out << line;
  for (const auto& c : counts) {
    if (!c.skipped.empty()) {
      out << c.name << "  skipped: " << c.skipped << "\n";
      continue;
    }
    const BenchmarkName n = parse_benchmark_name(c.name);
    const auto ref = reference.find(n.hot_path + "/" + n.shape);
    std::string ratio;
    if (ref != reference.end() && n.who != "reference") {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f×", ref->second / c.per_iteration);
      ratio = text;
    }
    std::snprintf(line, sizeof line, "%-*s %18.0f %12s\n", width, c.name.c_str(), c.per_iteration, ratio.c_str());
    out << line;
  }
  return out.str();
}

std::string instruction_counts_json(const std::vector<InstructionCount>& counts) {
  nlohmann::json benchmarks = nlohmann::json::array();
  for (const auto& c : counts) {
    benchmarks.push_back({{"name", c.name},
                          {"instructions_per_iteration", c.per_iteration},
                          {"iterations", c.iterations},
                          {"skipped", c.skipped}});
  }
  return nlohmann::json{{"unit", "instructions"}, {"benchmarks", benchmarks}}.dump(2) + "\n";
}

}  // namespace weft::harness
