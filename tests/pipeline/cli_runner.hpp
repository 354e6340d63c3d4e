// Runs the weft CLI (path in WEFT_CLI, set by CMake) as a user would and captures what it prints.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace weft::testing_cli {

struct CliRun {
  int exit_code;       // -1 when the command could not run or did not exit normally
  std::string output;  // stdout and stderr together
};

// `environment` is prefixed to the command line, e.g. "OCL_ICD_VENDORS=/nowhere".
inline CliRun run_weft(const std::string& arguments, const std::string& environment = "") {
  const std::string command = environment + " " WEFT_CLI " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace weft::testing_cli
