// Runs `weft trials` for the trials tests and reads its JSON.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace weft::testing_cli {

struct TrialsRun {
  CliRun cli;
  nlohmann::json json;  // empty unless the run exited 0
};

// `weft trials ARGUMENTS --json F`, F a file of this process named after `name`.
inline TrialsRun run_trials(const std::string& arguments, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("weft-trials-cli-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path json = dir / (name + ".json");
  TrialsRun run{run_weft("trials " + arguments + " --json " + json.string()), {}};
  if (run.cli.exit_code == 0) run.json = nlohmann::json::parse(std::ifstream(json));
  return run;
}

// Seed 3's first two episodes (a towel, then shorts) on the small forests of the `small_loop_forest` fixture.
inline TrialsRun run_two_trials(const std::string& jobs) {
  return run_trials("--task fold-from-pile --trials 2 --seed 3 --train-instances 3 --jobs " + jobs, "trials-" + jobs);
}

}  // namespace weft::testing_cli
