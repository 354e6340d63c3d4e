// Tracing a whole CLI command (trace_option.hpp).
#include "trace_option.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "weft/core/trace.hpp"

namespace weft::cli {

Command with_trace_option(Command command) {
  auto path = std::make_shared<std::string>();
  command.app->add_option("--trace", *path, "Write a Chrome trace-event JSON of this run (opens in Perfetto)");
  auto scope_name = std::make_shared<const std::string>("weft " + command.app->get_name());
  return {command.app, [run = command.run, path, scope_name] {
            if (path->empty()) return run();
            trace::start();
            int code = exit_ok;
            {
              const trace::Scope scope(*scope_name, "cli");
              code = run();
            }
            trace::stop();
            trace::write_chrome_json(*path);
            std::fprintf(stderr, "weft: trace written to %s (%zu events)\n", path->c_str(), trace::events().size());
            return code;
          }};
}

}  // namespace weft::cli
