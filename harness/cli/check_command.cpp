// `weft check [HOTPATH|all] [--backend B|all] [--cases N] [--seed S]`: fast backends against the reference.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/harness/check/check.hpp"

namespace weft::cli {
namespace {

struct CheckArgs {
  std::string hot_path = "all";
  std::string backend = "all";
  harness::CheckOptions options;
  bool json = false;
};

std::vector<HotPath> chosen_hot_paths(const std::string& name) {
  if (name == "all") return {all_hot_paths.begin(), all_hot_paths.end()};
  return {parse_hot_path(name)};
}

// "all" means every fast backend; the reference is the spec and is not checked against itself.
std::vector<Backend> chosen_backends(const std::string& name) {
  if (name == "all") return {Backend::simd, Backend::opencl};
  const std::optional<Backend> backend = parse_backend(name);
  if (!backend) return {Backend::simd};  // "best" on a CPU machine
  return {*backend};
}

void print_table(const std::vector<harness::CheckResult>& results) {
  std::printf("%-12s %-10s %6s %12s %12s %-12s %s\n", "hot path", "backend", "cases", "max abs err", "max rel err",
              "tolerance", "verdict");
  for (const auto& r : results) {
    const char* verdict = !r.usable ? "skipped" : r.passed ? "pass" : "FAIL";
    std::printf("%-12s %-10s %6d %12.3g %12.3g %-12s %s\n", std::string(to_string(r.hot_path)).c_str(),
                std::string(to_string(r.backend)).c_str(), r.cases, r.max_abs_error, r.max_rel_error,
                r.tolerance.c_str(), verdict);
    if (!r.failure.empty()) std::printf("    %s\n", r.failure.c_str());
  }
}

void print_json(const std::vector<harness::CheckResult>& results) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : results) {
    out.push_back({{"hot_path", to_string(r.hot_path)},
                   {"backend", to_string(r.backend)},
                   {"usable", r.usable},
                   {"cases", r.cases},
                   {"max_abs_error", r.max_abs_error},
                   {"max_rel_error", r.max_rel_error},
                   {"tolerance", r.tolerance},
                   {"passed", r.passed},
                   {"failure", r.failure}});
  }
  std::cout << out.dump(2) << "\n";
}

}  // namespace

Command add_check_command(CLI::App& weft) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* app = weft.add_subcommand("check", "Cross-check fast backends against the reference on random cases");
  app->add_option("hot_path", args->hot_path, "Hot path to check, or all")->capture_default_str();
  app->add_option("--backend", args->backend, "reference|simd|opencl|best|all")->capture_default_str();
  app->add_option("--cases", args->options.cases, "Random cases per hot path and backend")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--seed", args->options.seed, "Seed of the random cases")->capture_default_str();
  app->add_option("--threads", args->options.threads, "Threads for the fast backend (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->envname("WEFT_THREADS");
  app->add_flag("--json", args->json, "Print JSON instead of a table");
  return with_trace_option({app, [args] {
                              std::vector<harness::CheckResult> results;
                              bool all_passed = true;
                              bool named_backend_skipped = false;  // a backend asked for by name must be able to run
                              for (HotPath h : chosen_hot_paths(args->hot_path)) {
                                for (Backend b : chosen_backends(args->backend)) {
                                  results.push_back(harness::check(h, b, args->options));
                                  all_passed &= results.back().passed;
                                  named_backend_skipped |= !results.back().usable && args->backend != "all";
                                }
                              }
                              if (args->json)
                                print_json(results);
                              else
                                print_table(results);
                              if (!all_passed) return exit_failed;
                              return named_backend_skipped ? exit_bad_input : exit_ok;
                            }});
}

}  // namespace weft::cli
