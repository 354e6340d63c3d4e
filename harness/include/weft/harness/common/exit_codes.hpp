// The weft CLI's exit codes, stable for scripts, and the code an escaped exception maps to.
#pragma once

#include <exception>

namespace weft::harness {

inline constexpr int exit_ok = 0;         // the command did what it was asked
inline constexpr int exit_failed = 1;     // it ran, and a check, comparison or robot task failed
inline constexpr int exit_bad_input = 2;  // bad usage or bad input (weft::Error naming what is wrong)
inline constexpr int exit_internal = 3;   // an internal error: a bug or a failing device, not the caller's fault

// exit_bad_input for a weft::Error about the caller's input or an unusable backend; exit_internal for a
// device that failed at run time (ErrorCode::device_failure) and for any exception that is not weft::Error.
int exit_code_for(const std::exception& e);

}  // namespace weft::harness
