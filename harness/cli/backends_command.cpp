// `weft backends`: hot path × backend × usable, with the SIMD target and the OpenCL device.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "weft/kernels/registry.hpp"

namespace weft::cli {

Command add_backends_command(CLI::App& weft) {
  auto json = std::make_shared<bool>(false);
  CLI::App* app = weft.add_subcommand("backends", "List every hot path's backends and whether they run here");
  app->add_flag("--json", *json, "Print JSON instead of a table");
  return {app, [json] {
            const std::vector<BackendStatus> table = backend_table();
            if (*json) {
              nlohmann::json out = nlohmann::json::array();
              for (const auto& s : table) {
                out.push_back({{"hot_path", to_string(s.hot_path)},
                               {"backend", to_string(s.backend)},
                               {"usable", s.usable},
                               {"detail", s.detail}});
              }
              std::cout << out.dump(2) << "\n";
              return exit_ok;
            }
            std::printf("%-12s %-10s %-7s %s\n", "hot path", "backend", "usable", "detail");
            for (const auto& s : table) {
              std::printf("%-12s %-10s %-7s %s\n", std::string(to_string(s.hot_path)).c_str(),
                          std::string(to_string(s.backend)).c_str(), s.usable ? "yes" : "no", s.detail.c_str());
            }
            return exit_ok;
          }};
}

}  // namespace weft::cli
