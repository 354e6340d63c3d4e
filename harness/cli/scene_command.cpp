// `weft scene NAME [--seed S] [--exact] [--smooth] --out DIR` renders a named hw_emul scene and writes every output
// file; `weft scene --list` lists the scenes.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "trace_option.hpp"
#include "weft/core/error.hpp"
#include "weft/hw_emul/depth_renderer.hpp"
#include "weft/hw_emul/named_scenes.hpp"
#include "weft/hw_emul/scene_files.hpp"

namespace weft::cli {
namespace {

struct SceneArgs {
  std::string name;
  std::uint64_t seed = 1;
  std::string out;
  bool list = false;
  bool exact = false;
  bool smooth = false;
};

int list_scenes() {
  for (const auto& s : hw_emul::named_scenes()) {
    std::printf("%-16s %s\n", s.name.c_str(), s.description.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_scene_command(CLI::App& weft) {
  auto args = std::make_shared<SceneArgs>();
  CLI::App* app = weft.add_subcommand("scene", "Render a named emulated scene and write its files");
  app->add_option("name", args->name, "Scene name (see --list)");
  app->add_option("--seed", args->seed, "Seed for garments, placement and sensor noise")->capture_default_str();
  app->add_option("--out", args->out, "Output folder (created if missing)");
  app->add_flag("--exact", args->exact, "Noise-free depth (no sensor model)");
  app->add_flag("--smooth", args->smooth, "Render garments as their smooth subdivision surface, not 2 cm facets");
  app->add_flag("--list", args->list, "List the named scenes");
  return with_trace_option({app, [args] {
                              if (args->list) return list_scenes();
                              require(!args->name.empty() && !args->out.empty(), ErrorCode::invalid_argument,
                                      "weft scene needs a scene name and --out DIR (or --list)");
                              hw_emul::Scene scene = hw_emul::make_named_scene(args->name, args->seed);
                              if (args->smooth) hw_emul::smooth_garments(scene);
                              hw_emul::SensorModel model;
                              model.enabled = !args->exact;
                              const hw_emul::RenderedFrame frame =
                                  hw_emul::DepthRenderer(scene).render(args->seed, model);
                              std::filesystem::create_directories(args->out);
                              hw_emul::write_scene_files(scene, frame, args->seed, args->out);
                              std::printf("wrote %s (seed %llu) to %s\n", args->name.c_str(),
                                          static_cast<unsigned long long>(args->seed), args->out.c_str());
                              return exit_ok;
                            }});
}

}  // namespace weft::cli
