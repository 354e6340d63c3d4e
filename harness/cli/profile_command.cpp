// `weft profile HOTPATH [--backend B] [--seconds N] [--size WxH] [--input FILE] [--threads N]` and
// `weft profile --bandwidth`: a steady loop for profilers, with throughput against the memory bandwidth.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/harness/profile/bandwidth.hpp"
#include "weft/harness/profile/profile.hpp"

namespace weft::cli {
namespace {

struct ProfileArgs {
  harness::ProfileOptions options;
  std::string size;
  bool bandwidth_only = false;
};

// "640x480" → width, height.
void parse_size(const std::string& text, int& width, int& height) {
  char tail = 0;
  const bool parsed = std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) == 2;
  require(parsed && width > 0 && height > 0 && width <= 16384 && height <= 16384, ErrorCode::invalid_argument,
          "--size '" + text + "' is not WxH with both between 1 and 16384");
}

int run_profile(ProfileArgs& args) {
  if (args.bandwidth_only) {
    std::printf("%s", harness::format_bandwidth(harness::measure_bandwidth(args.options.threads)).c_str());
    return exit_ok;
  }
  if (!args.size.empty()) parse_size(args.size, args.options.width, args.options.height);
  const harness::ProfileReport report = harness::profile(args.options);
  const harness::Bandwidth bandwidth = harness::measure_bandwidth(args.options.threads);
  std::printf("%s", harness::format_profile(report, &bandwidth).c_str());
  return exit_ok;
}

}  // namespace

Command add_profile_command(CLI::App& weft) {
  auto args = std::make_shared<ProfileArgs>();
  CLI::App* app = weft.add_subcommand("profile", "Run one hot path in a steady loop (for perf, callgrind, heaptrack)");
  std::string known;
  for (const auto& h : harness::profiled_hot_paths()) known += (known.empty() ? "" : ", ") + std::string(h.name);
  app->add_option("hot_path", args->options.hot_path, "Hot path to run: " + known)->capture_default_str();
  app->add_option("--backend", args->options.backend, "reference, simd, opencl or best")->capture_default_str();
  app->add_option("--seconds", args->options.seconds, "How long to loop")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--size", args->size, "Resample the frame to WxH (default: the frame's own size)");
  app->add_option("--input", args->options.input,
                  "16-bit depth PNG/TIFF, or 'synthetic' (default: a CloPeMa frame from ../shared/data)");
  app->add_option("--threads", args->options.threads, "Threads (0: every core)")->check(CLI::NonNegativeNumber);
  app->add_option("--seed", args->options.seed, "Seed of a generated frame")->capture_default_str();
  app->add_flag("--bandwidth", args->bandwidth_only, "Only measure this machine's memory bandwidth");
  return with_trace_option({app, [args] { return run_profile(*args); }});
}

}  // namespace weft::cli
