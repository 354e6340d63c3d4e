// The weft CLI's subcommands. Each adds itself to the app and returns what to run when it was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace weft::cli {

// Exit codes, stable for scripts: 0 ok; 1 a check or comparison failed; 2 bad usage or bad input.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failed = 1;
inline constexpr int exit_bad_input = 2;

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

}  // namespace weft::cli
