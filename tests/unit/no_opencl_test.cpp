// Run with OCL_ICD_VENDORS pointing at an empty folder (see CMakeLists.txt): no OpenCL platform exists, so
// the opencl backend must be reported unusable, refused when forced, and fallen back from loudly.
#include <gtest/gtest.h>

#include <string>

#include "weft/core/error.hpp"
#include "weft/kernels/integral.hpp"
#include "weft/kernels/registry.hpp"

namespace weft {
namespace {

TEST(NoOpenCL, ReportedUnusableWithAReason) {
  const BackendStatus s = backend_status(HotPath::integral, Backend::opencl);
  EXPECT_FALSE(s.usable);
  EXPECT_NE(s.detail.find("OpenCL"), std::string::npos) << s.detail;
}

TEST(NoOpenCL, ForcedBackendIsAnErrorNotACrash) {
  ExecutionContext ctx;
  ctx.backend = Backend::opencl;
  Image<float> src(8, 8, 1, 1.0f);
  try {
    (void)integral::compute<double>(src.view(), ctx);
    FAIL() << "opencl ran without a platform";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::backend_unavailable);
    EXPECT_NE(std::string(e.what()).find("opencl"), std::string::npos) << e.what();
  }
}

TEST(NoOpenCL, FallbackIsAnnouncedOnceAndGivesTheRightAnswer) {
  ExecutionContext ctx;
  ctx.backend = Backend::opencl;
  ctx.allow_fallback = true;
  Image<float> src(8, 8, 1, 1.0f);
  testing::internal::CaptureStderr();
  const Image<double> first = integral::compute<double>(src.view(), ctx);
  const Image<double> second = integral::compute<double>(src.view(), ctx);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(first.at(8, 8), 64.0);
  EXPECT_EQ(second.at(8, 8), 64.0);
  EXPECT_NE(err.find("falling back to simd"), std::string::npos) << err;
  EXPECT_EQ(err.find("falling back", err.find("falling back") + 1), std::string::npos) << "announced twice: " << err;
}

}  // namespace
}  // namespace weft
