// A scratch file path of this test process: ctest runs each test case as its own process, in parallel, so
// the process id keeps one case's files from being overwritten or removed by another's.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace weft::testing_scratch {

inline std::string scratch_path(const std::string& prefix, const std::string& name) {
  return (std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace weft::testing_scratch
