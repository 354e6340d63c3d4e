// `weft register SOURCE TARGET [--nonrigid] [--json F] [--out MESH] ...`: seed 003 §IV-A's registration of
// a source mesh (or cloud) to a target mesh (or cloud): PLY, OBJ or organized PCD. Prints the scale, the
// rigid motion, iterations, the final RMS distance and the time of each stage.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "read_surface.hpp"
#include "weft/core/error.hpp"
#include "weft/engine/registration/registration.hpp"
#include "weft/io/mesh_io.hpp"

namespace weft::cli {
namespace {

struct RegisterArgs {
  std::string source, target, json_path, out_path;
  bool nonrigid = false;
  bool no_scale = false;
  int resolution = 128;
  float padding_m = 0.1f;
  int max_iterations = 100;
  std::string backend = "best";
};

nlohmann::json report_json(const engine::RegistrationResult& r, double total_ms) {
  nlohmann::json rotation = nlohmann::json::array();
  for (int row = 0; row < 3; ++row)
    rotation.push_back({r.total.rotation(row, 0), r.total.rotation(row, 1), r.total.rotation(row, 2)});
  nlohmann::json j{{"scale", r.scale},
                   {"rotation", rotation},
                   {"translation_m", {r.total.translation.x(), r.total.translation.y(), r.total.translation.z()}},
                   {"iterations", r.rigid.iterations},
                   {"converged", r.rigid.converged},
                   {"rms_m", r.rigid.rms_m},
                   {"correspondences", r.rigid.correspondences},
                   {"field_ms", r.field_ms},
                   {"rigid_ms", r.rigid_ms},
                   {"total_ms", total_ms}};
  if (r.deformed) {
    j["nonrigid"] = {{"fit_before", r.nonrigid_before.fit},
                     {"fit_after", r.nonrigid_after.fit},
                     {"energy_before", r.nonrigid_before.total},
                     {"energy_after", r.nonrigid_after.total},
                     {"ms", r.nonrigid_ms}};
  }
  return j;
}

void print_report(const engine::RegistrationResult& r, double total_ms) {
  std::printf("scale        %.6f\n", r.scale);
  for (int row = 0; row < 3; ++row) {
    std::printf("%s [% .6f % .6f % .6f]\n", row == 0 ? "rotation    " : "            ", r.total.rotation(row, 0),
                r.total.rotation(row, 1), r.total.rotation(row, 2));
  }
  std::printf("translation  [% .6f % .6f % .6f] m\n", r.total.translation.x(), r.total.translation.y(),
              r.total.translation.z());
  std::printf("iterations   %d (%s)\n", r.rigid.iterations, r.rigid.converged ? "converged" : "maximum reached");
  std::printf("rms          %.3f mm over %d correspondences\n", r.rigid.rms_m * 1e3, r.rigid.correspondences);
  if (r.deformed) {
    std::printf("non-rigid    E_fit %.4g -> %.4g, E %.4g -> %.4g\n", r.nonrigid_before.fit, r.nonrigid_after.fit,
                r.nonrigid_before.total, r.nonrigid_after.total);
  }
  std::printf("time         %.1f ms (field %.1f, rigid %.1f, non-rigid %.1f)\n", total_ms, r.field_ms, r.rigid_ms,
              r.nonrigid_ms);
}

int run_register(const RegisterArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const TriangleMesh source = read_surface(args.source);
  const TriangleMesh target = read_surface(args.target);
  ExecutionContext ctx = ExecutionContext::from_environment();
  if (args.backend != "best" || !ctx.backend) ctx.backend = parse_backend(args.backend);
  engine::RegistrationOptions options;
  options.grid_resolution = args.resolution;
  options.grid_padding_m = args.padding_m;
  options.scale = !args.no_scale;
  options.icp.max_iterations = args.max_iterations;
  options.nonrigid = args.nonrigid;
  const engine::RegistrationResult r = engine::register_meshes(source, target, options, ctx);
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  print_report(r, total_ms);
  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    file << report_json(r, total_ms).dump(2) << "\n";
    require(static_cast<bool>(file), ErrorCode::bad_file, "cannot write " + args.json_path);
  }
  if (!args.out_path.empty()) {
    require(!r.registered.triangles.empty(), ErrorCode::invalid_argument, "--out needs a source mesh, not a cloud");
    if (lower_extension(args.out_path) == ".obj")
      io::write_obj(args.out_path, r.registered);
    else
      io::write_ply(args.out_path, r.registered);
  }
  return exit_ok;
}

}  // namespace

Command add_register_command(CLI::App& weft) {
  auto args = std::make_shared<RegisterArgs>();
  CLI::App* app = weft.add_subcommand("register", "register SOURCE to TARGET: scale, distance-field ICP, non-rigid");
  app->add_option("SOURCE", args->source, "source mesh or cloud (.ply, .obj, .pcd)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("TARGET", args->target, "target mesh or cloud (.ply, .obj, .pcd)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_flag("--nonrigid", args->nonrigid, "deform the rigidly registered source toward the target (eqs. 8-13)");
  app->add_flag("--no-scale", args->no_scale, "skip the scaling of eqs. 6-7");
  app->add_option("--json", args->json_path, "also write the report as JSON");
  app->add_option("--out", args->out_path, "write the registered source mesh (.ply or .obj)");
  app->add_option("--resolution", args->resolution, "distance-field grid points per axis")
      ->capture_default_str()
      ->check(CLI::Range(2, 1024));
  app->add_option("--padding", args->padding_m, "grid padding around the target, metres")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app->add_option("--iterations", args->max_iterations, "maximum ICP iterations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--backend", args->backend, "reference|simd|opencl|best")->capture_default_str();
  return {app, [args] { return run_register(*args); }};
}

}  // namespace weft::cli
