// weft: the command-line front of the engine (backends, check, bench, ...). See `weft --help`.
#include <cstdio>
#include <exception>
#include <vector>

#include "commands.hpp"
#include "weft/core/error.hpp"
#include "weft/kernels/registry.hpp"

int main(int argc, char** argv) {
  CLI::App weft{"weft: perception hot paths for robots that handle clothes"};
  weft.require_subcommand(1);
  const std::vector<weft::cli::Command> commands{
      weft::cli::add_backends_command(weft), weft::cli::add_check_command(weft),
      weft::cli::add_thin_command(weft),     weft::cli::add_pickup_command(weft),
      weft::cli::add_boundary_command(weft), weft::cli::add_bench_command(weft),
      weft::cli::add_scene_command(weft),    weft::cli::add_compare_command(weft),
      weft::cli::add_profile_command(weft),  weft::cli::add_loop_command(weft),
      weft::cli::add_finddd_command(weft),   weft::cli::add_register_command(weft),
      weft::cli::add_regrasp_command(weft),  weft::cli::add_arf_command(weft),
      weft::cli::add_robot_command(weft),    weft::cli::add_trials_command(weft),
  };
  try {
    weft.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = weft.exit(e);
    return code == 0 ? weft::cli::exit_ok : weft::cli::exit_bad_input;
  }
  try {
    weft::validate_environment();
    for (const auto& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const std::exception& e) {
    const int code = weft::harness::exit_code_for(e);
    std::fprintf(stderr, "weft: %s%s\n", code == weft::cli::exit_internal ? "internal error: " : "", e.what());
    return code;
  } catch (...) {
    std::fprintf(stderr, "weft: internal error: an exception of unknown type\n");
    return weft::cli::exit_internal;
  }
  std::fprintf(stderr, "weft: internal error: no subcommand ran\n");
  return weft::cli::exit_internal;
}
