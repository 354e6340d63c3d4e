// The CLI's exit codes: bad input is 2, an internal error (a failing device, a stray exception) is 3.
#include "weft/harness/common/exit_codes.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "weft/core/error.hpp"

namespace weft::harness {
namespace {

TEST(ExitCodes, BadInputAndUnusableBackendsAreTheCallersFault) {
  EXPECT_EQ(exit_code_for(Error(ErrorCode::invalid_argument, "a 0x0 image")), exit_bad_input);
  EXPECT_EQ(exit_code_for(Error(ErrorCode::bad_file, "truncated PNG")), exit_bad_input);
  EXPECT_EQ(exit_code_for(Error(ErrorCode::backend_unavailable, "no OpenCL device")), exit_bad_input);
}

TEST(ExitCodes, AFailingDeviceAndOtherExceptionsAreInternal) {
  EXPECT_EQ(exit_code_for(Error(ErrorCode::device_failure, "clEnqueueNDRangeKernel: -5")), exit_internal);
  EXPECT_EQ(exit_code_for(std::logic_error("broken invariant")), exit_internal);
  EXPECT_EQ(exit_code_for(std::bad_alloc()), exit_internal);
}

}  // namespace
}  // namespace weft::harness
