// Error messages carry their code's name in front, so a log line says what kind of failure it was.
#include "weft/core/error.hpp"

namespace weft {

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::invalid_argument: return "invalid argument";
    case ErrorCode::size_mismatch: return "size mismatch";
    case ErrorCode::bad_file: return "bad file";
    case ErrorCode::backend_unavailable: return "backend unavailable";
    case ErrorCode::overflow: return "overflow";
    case ErrorCode::device_failure: return "device failure";
  }
  return "error";
}

namespace {

std::string with_code(ErrorCode code, const std::string& message) {
  std::string text(to_string(code));
  text.append(": ").append(message);
  return text;
}

}  // namespace

Error::Error(ErrorCode code, const std::string& message) : std::runtime_error(with_code(code, message)), code_(code) {}

}  // namespace weft
