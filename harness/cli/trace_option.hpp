// `--trace FILE` for a subcommand: the whole command becomes one "cli" scope and the trace is written at the end.
#pragma once

#include "commands.hpp"

namespace weft::cli {

// Adds the option to command.app and returns the command with its run wrapped.
Command with_trace_option(Command command);

}  // namespace weft::cli
