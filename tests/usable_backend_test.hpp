// The fixture of a test suite parameterized over backends: a backend that cannot run the hot path on this
// machine is skipped, visibly, with the reason, and each instance is named by its backend.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "weft/kernels/registry.hpp"

namespace weft {

template <HotPath hot_path>
class UsableBackendTest : public testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    const BackendStatus s = backend_status(hot_path, GetParam());
    if (!s.usable) GTEST_SKIP() << to_string(GetParam()) << " unusable here: " << s.detail;
  }
};

// INSTANTIATE_TEST_SUITE_P's name generator: ".../simd", ".../opencl".
inline std::string backend_name(const testing::TestParamInfo<Backend>& info) {
  return std::string(to_string(info.param));
}

}  // namespace weft
