// The weft CLI's subcommands. Each adds itself to the app and returns what to run when it was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

#include "weft/harness/common/exit_codes.hpp"

namespace weft::cli {

// Exit codes, stable for scripts (weft/harness/common/exit_codes.hpp says which is which).
using harness::exit_bad_input;
using harness::exit_failed;
using harness::exit_internal;
using harness::exit_ok;

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command add_backends_command(CLI::App& weft);
Command add_check_command(CLI::App& weft);
Command add_thin_command(CLI::App& weft);
Command add_pickup_command(CLI::App& weft);
Command add_boundary_command(CLI::App& weft);
Command add_bench_command(CLI::App& weft);
Command add_scene_command(CLI::App& weft);
Command add_compare_command(CLI::App& weft);
Command add_profile_command(CLI::App& weft);
Command add_loop_command(CLI::App& weft);
Command add_finddd_command(CLI::App& weft);
Command add_register_command(CLI::App& weft);
Command add_regrasp_command(CLI::App& weft);
Command add_arf_command(CLI::App& weft);
Command add_robot_command(CLI::App& weft);
Command add_trials_command(CLI::App& weft);

}  // namespace weft::cli
