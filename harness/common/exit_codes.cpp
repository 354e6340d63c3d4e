// The exit code an exception that reached the CLI's top maps to.
#include "weft/harness/common/exit_codes.hpp"

#include "weft/core/error.hpp"

namespace weft::harness {

int exit_code_for(const std::exception& e) {
  const auto* error = dynamic_cast<const Error*>(&e);
  if (error == nullptr || error->code() == ErrorCode::device_failure) return exit_internal;
  return exit_bad_input;
}

}  // namespace weft::harness
