// The steady profiling loop and its report (profile.hpp).
#include "weft/harness/profile/profile.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "weft/core/error.hpp"
#include "weft/core/trace.hpp"
#include "weft/harness/common/depth_input.hpp"
#include "weft/harness/common/progress.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::harness {
namespace {

constexpr std::array hot_paths{
#define WEFT_HOT_PATH(name, strict_fp) ProfiledHotPath{#name, name##_workload},
#include "weft/kernels/hot_paths.def"
#undef WEFT_HOT_PATH
};

const ProfiledHotPath& find_hot_path(const std::string& name) {
  std::string known;
  for (const auto& h : hot_paths) {
    if (name == h.name) return h;
    known += (known.empty() ? "" : ", ") + std::string(h.name);
  }
  throw Error(ErrorCode::invalid_argument, "weft profile has no hot path '" + name + "' (it has: " + known + ")");
}

// Named phases, not inlined, so that perf report and callgrind show them as functions of their own.
[[gnu::noinline]] Workload profile_phase_prepare(const ProfiledHotPath& h, ConstImageView<std::uint16_t> depth,
                                                 const ExecutionContext& ctx) {
  const trace::Scope scope("prepare", "profile");
  return h.prepare(depth, ctx);
}

[[gnu::noinline]] double profile_phase_iteration(const Workload& workload) {
  const trace::Scope scope("iteration", "profile");
  const auto start = std::chrono::steady_clock::now();
  workload.iteration();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> profile_phase_steady_loop(const Workload& workload, double seconds) {
  Progress progress("weft profile", 0);
  std::vector<double> times;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  while (elapsed < seconds || times.empty()) {
    times.push_back(profile_phase_iteration(workload));
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (times.size() % 64 == 1) {
      progress.update(times.size(), "iterations, " + format_duration(std::max(0.0, seconds - elapsed)) + " to go");
    }
  }
  return times;
}

}  // namespace

std::span<const ProfiledHotPath> profiled_hot_paths() { return hot_paths; }

double percentile(std::vector<double> values, double fraction) {
  require(!values.empty(), ErrorCode::invalid_argument, "percentile of no values");
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

ProfileReport profile(const ProfileOptions& options) {
  require(options.seconds > 0 && std::isfinite(options.seconds), ErrorCode::invalid_argument,
          "--seconds must be positive");
  const ProfiledHotPath& hot_path = find_hot_path(options.hot_path);
  ExecutionContext ctx;
  ctx.backend = parse_backend(options.backend);
  ctx.threads = options.threads;
  const DepthInput input = load_depth_input(options.input, options.width, options.height, options.seed);

  const Workload workload = profile_phase_prepare(hot_path, input.depth.view(), ctx);
  profile_phase_iteration(workload);  // warm-up: OpenCL builds its program, pages are touched
  ProfileReport report;
  report.hot_path = hot_path.name;
  report.backend = to_string(select_backend(parse_hot_path(hot_path.name), ctx));
  report.input = input.description;
  report.width = input.depth.width();
  report.height = input.depth.height();
  report.iteration_ms = profile_phase_steady_loop(workload, options.seconds);
  report.median_ms = percentile(report.iteration_ms, 0.5);
  report.p90_ms = percentile(report.iteration_ms, 0.9);
  report.pixels = workload.pixels;
  report.bytes = workload.bytes;
  return report;
}

std::string format_bandwidth(const Bandwidth& b) {
  char text[256];
  std::snprintf(text, sizeof text,
                "memory bandwidth: copy %.1f GB/s, triad %.1f GB/s (STREAM-like, %d threads, 3 arrays of %zu MiB)\n",
                b.copy_gb_s, b.triad_gb_s, b.threads, b.array_bytes >> 20);
  return text;
}

std::string format_profile(const ProfileReport& r, const Bandwidth* bandwidth) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "hot path:   %s (%s backend)\ninput:      %s, %dx%d\niterations: %zu\n"
                "per iteration: median %.3f ms, p90 %.3f ms\n"
                "throughput: %.1f Mpixel/s, %.2f GB/s (at least %.1f MB moved per iteration)\n",
                r.hot_path.c_str(), r.backend.c_str(), r.input.c_str(), r.width, r.height, r.iteration_ms.size(),
                r.median_ms, r.p90_ms, r.pixels_per_second() * 1e-6, r.gb_per_second(), r.bytes * 1e-6);
  std::string out = text;
  if (bandwidth != nullptr) {
    out += format_bandwidth(*bandwidth);
    std::snprintf(text, sizeof text, "bandwidth share: %.0f%% of triad%s\n",
                  100 * r.gb_per_second() / bandwidth->triad_gb_s,
                  r.bytes < static_cast<double>(bandwidth->array_bytes) / 4
                      ? " (the working set may fit in the last-level cache, so this can exceed 100%)"
                      : "");
    out += text;
  }
  return out;
}

}  // namespace weft::harness
