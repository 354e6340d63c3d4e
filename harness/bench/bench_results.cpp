// Benchmark JSON → medians → speed-up ratios. Only real time is used: it is what a robot waits for.
#include "weft/harness/bench/bench_results.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

double to_ms(double value, const std::string& unit) {
  if (unit == "ns") return value * 1e-6;
  if (unit == "us") return value * 1e-3;
  if (unit == "ms") return value;
  if (unit == "s") return value * 1e3;
  throw Error(ErrorCode::bad_file, "unknown time unit '" + unit + "' in benchmark JSON");
}

bool is_peer(const std::string& who) { return who != "reference" && who != "simd" && who != "opencl"; }

std::string format_ms(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, ms < 10 ? "%.3f" : "%.1f", ms);
  return text;
}

std::string format_ratio(double ratio) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f×", ratio);
  return text;
}

}  // namespace

double BenchmarkSamples::median_ms() const {
  std::vector<double> sorted = real_time_ms;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  if (n == 0) return 0;
  return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

std::vector<BenchmarkSamples> read_benchmark_json(const std::string& path) {
  std::ifstream file(path);
  require(file.good(), ErrorCode::bad_file, path + ": cannot open benchmark JSON");
  // Google Benchmark writes a counter's undefined aggregate (e.g. the spread of a constant) as a bare NaN
  // or inf, which JSON does not allow; Python's reader accepts it, so weft's does too, reading it as null.
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  static const std::regex non_finite(R"(:\s*-?(NaN|nan|inf|Infinity)\b)");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(std::regex_replace(text, non_finite, ": null"));
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::bad_file, path + ": not valid JSON (" + e.what() + ")");
  }
  require(json.contains("benchmarks") && json["benchmarks"].is_array(), ErrorCode::bad_file,
          path + ": no \"benchmarks\" array; is this Google Benchmark JSON output?");

  std::vector<BenchmarkSamples> runs;
  std::map<std::string, std::size_t> index;
  for (const auto& entry : json["benchmarks"]) {
    // Aggregates (mean, median, stddev) are recomputed from the repetitions themselves.
    if (entry.value("run_type", "iteration") != "iteration") continue;
    const std::string name = entry.value("run_name", entry.value("name", ""));
    require(!name.empty() && entry.contains("real_time"), ErrorCode::bad_file,
            path + ": a benchmark entry lacks name or real_time");
    const double ms = to_ms(entry["real_time"].get<double>(), entry.value("time_unit", "ns"));
    auto [it, inserted] = index.try_emplace(name, runs.size());
    if (inserted) runs.push_back({name, {}});
    runs[it->second].real_time_ms.push_back(ms);
  }
  return runs;
}

BenchmarkName parse_benchmark_name(const std::string& name) {
  BenchmarkName parsed;
  std::vector<std::string> parts;
  std::stringstream stream(name);
  for (std::string part; std::getline(stream, part, '/');) parts.push_back(part);
  if (!parts.empty() && parts.back() == "real_time") parts.pop_back();  // Google Benchmark's UseRealTime() suffix
  if (parts.size() < 4 || parts.back().rfind("threads:", 0) != 0) return parsed;
  parsed.hot_path = parts[0];
  parsed.who = parts[1];
  for (std::size_t i = 2; i + 1 < parts.size(); ++i) parsed.shape += (i > 2 ? "/" : "") + parts[i];
  parsed.threads = std::atoi(parts.back().c_str() + 8);
  parsed.valid = parsed.threads > 0;
  return parsed;
}

std::vector<Speedup> speedups(const std::vector<BenchmarkSamples>& runs) {
  std::map<std::string, double> reference_ms;                    // hot_path/shape
  std::map<std::string, std::map<std::string, double>> peer_ms;  // hot_path/shape/threads -> peer -> ms
  for (const auto& run : runs) {
    const BenchmarkName n = parse_benchmark_name(run.name);
    if (!n.valid) continue;
    if (n.who == "reference") reference_ms[n.hot_path + "/" + n.shape] = run.median_ms();
    if (is_peer(n.who)) peer_ms[n.hot_path + "/" + n.shape + "/" + std::to_string(n.threads)][n.who] = run.median_ms();
  }
  std::vector<Speedup> result;
  for (const auto& run : runs) {
    const BenchmarkName n = parse_benchmark_name(run.name);
    const double median = run.median_ms();
    if (!n.valid || is_peer(n.who) || n.who == "reference" || median <= 0) continue;
    Speedup speedup{run.name, n, median, std::nullopt, {}};
    const auto ref = reference_ms.find(n.hot_path + "/" + n.shape);
    if (ref != reference_ms.end()) speedup.over_reference = ref->second / median;
    const auto peers = peer_ms.find(n.hot_path + "/" + n.shape + "/" + std::to_string(n.threads));
    if (peers != peer_ms.end()) {
      for (const auto& [peer, ms] : peers->second) speedup.over_peers[peer] = ms / median;
    }
    result.push_back(std::move(speedup));
  }
  return result;
}

std::string summarize_benchmarks(const std::vector<BenchmarkSamples>& runs) {
  std::map<std::string, Speedup> by_name;
  for (auto& s : speedups(runs)) by_name.emplace(s.name, std::move(s));
  std::ostringstream out;
  out << "| benchmark | median ms | min–max ms | reps | × reference | × peer |\n";
  out << "|---|---:|---:|---:|---:|---|\n";
  for (const auto& run : runs) {
    const auto [lo, hi] = std::minmax_element(run.real_time_ms.begin(), run.real_time_ms.end());
    out << "| " << run.name << " | " << format_ms(run.median_ms()) << " | " << format_ms(*lo) << "–" << format_ms(*hi)
        << " | " << run.real_time_ms.size() << " | ";
    const auto s = by_name.find(run.name);
    if (s != by_name.end()) {
      if (s->second.over_reference) out << format_ratio(*s->second.over_reference);
      out << " | ";
      for (const auto& [peer, ratio] : s->second.over_peers) out << format_ratio(ratio) << " " << peer << " ";
      out << "|\n";
    } else {
      out << " | |\n";
    }
  }
  return out.str();
}

}  // namespace weft::harness
