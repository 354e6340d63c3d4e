// weft::Error: the one exception type for bad input, unusable backends and failed I/O.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace weft {

// What went wrong, so callers (and the CLI's exit codes) can tell bad input from an unusable backend.
enum class ErrorCode {
  invalid_argument,     // a value out of its documented range (0x0 image, NaN where none is allowed, ...)
  size_mismatch,        // two images or buffers that must agree in size do not
  bad_file,             // a file that is missing, corrupt, truncated or of the wrong kind
  backend_unavailable,  // the requested backend is not compiled in or not usable on this machine
  overflow,             // an integer result would not fit its type
  device_failure,       // an OpenCL call failed at run time
};

std::string_view to_string(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

// Throws Error(code, message) when the condition does not hold; keeps validation code one line per rule.
inline void require(bool condition, ErrorCode code, const std::string& message) {
  if (!condition) throw Error(code, message);
}

}  // namespace weft
