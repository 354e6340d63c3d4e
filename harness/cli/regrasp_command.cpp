// `weft regrasp REFERENCE RECONSTRUCTION --spec F [--nonrigid] [--scan F] [--json F]`: one step of seed 003's
// regrasp loop. Evaluates the objective of eq. (3) for the recognised grasp probabilities, tests f > ξ
// (§IV-C) and, when not converged, chooses the next regrasp anchor, registers the reference mesh to the
// reconstruction (§IV-A) and maps the anchor onto it (§IV-B); an IR sweep, if given, is refined by eq. (14).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "read_surface.hpp"
#include "weft/core/error.hpp"
#include "weft/engine/registration/registration.hpp"
#include "weft/engine/regrasp/ir_scan_refinement.hpp"
#include "weft/engine/regrasp/regrasp_objective.hpp"
#include "weft/engine/regrasp/regrasp_point.hpp"

namespace weft::cli {
namespace {

struct RegraspArgs {
  std::string reference, reconstruction, spec_path, scan_path, json_path;
  bool nonrigid = false;
  int resolution = 96;
  int max_iterations = 100;
  double scan_spacing_m = 0.001;
  double gripper_opening_m = 0.08;
};

// The spec: S_g as reference vertices, the targets as indices into it, σs, p(x_l, x_r | y) and ξ.
struct RegraspSpec {
  engine::AnchorPoints anchors;
  engine::RegraspGoal goal;
  engine::GraspProbabilities probabilities;
  double xi = 0;
};

int anchor_index(const nlohmann::json& spec, const char* key, std::size_t count) {
  const int i = spec.at(key).get<int>();
  require(i >= 0 && i < static_cast<int>(count), ErrorCode::invalid_argument,
          std::string(key) + " must index the anchors list");
  return i;
}

RegraspSpec read_spec(const std::string& path, const TriangleMesh& reference) {
  std::ifstream file(path);
  require(static_cast<bool>(file), ErrorCode::bad_file, "cannot read " + path);
  try {
    const nlohmann::json spec = nlohmann::json::parse(file);
    RegraspSpec s;
    s.anchors = engine::anchors_at(reference, spec.at("anchors").get<std::vector<int>>());
    s.goal.left_uv = s.anchors.uv[anchor_index(spec, "left_target", s.anchors.uv.size())];
    s.goal.right_uv = s.anchors.uv[anchor_index(spec, "right_target", s.anchors.uv.size())];
    s.goal.sigma_left = spec.at("sigma_left").get<double>();
    s.goal.sigma_right = spec.at("sigma_right").get<double>();
    const auto rows = spec.at("probabilities").get<std::vector<std::vector<double>>>();
    s.probabilities.setZero(static_cast<Eigen::Index>(rows.size()),
                            rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      require(rows[r].size() == rows[0].size(), ErrorCode::bad_file, path + ": probability rows differ in length");
      for (std::size_t c = 0; c < rows[r].size(); ++c)
        s.probabilities(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
    }
    s.xi = spec.at("xi").get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::bad_file, path + ": " + e.what());
  }
}

// One range per line, metres; "nan" for a sample without a return.
engine::IrScan read_scan(const std::string& path, double spacing_m) {
  std::ifstream file(path);
  require(static_cast<bool>(file), ErrorCode::bad_file, "cannot read " + path);
  engine::IrScan scan{{}, spacing_m};
  std::string line;
  while (std::getline(file, line)) {
    if (line.empty()) continue;
    try {
      scan.range_m.push_back(std::stof(line));
    } catch (const std::exception&) {
      throw Error(ErrorCode::bad_file, path + ": not a range: " + line);
    }
  }
  return scan;
}

int run_regrasp(const RegraspArgs& args) {
  const TriangleMesh reference = read_surface(args.reference);
  const RegraspSpec spec = read_spec(args.spec_path, reference);
  const double log_f = engine::log_regrasp_objective(spec.anchors, spec.goal, spec.probabilities);
  const bool converged = engine::regrasp_converged(log_f, spec.xi);
  std::printf("ln f         %.6g (xi %.6g)\n", log_f, spec.xi);
  std::printf("converged    %s\n", converged ? "yes" : "no");
  nlohmann::json report{{"log_objective", log_f}, {"converged", converged}};
  if (!converged) {
    const engine::RegraspChoice choice = engine::choose_regrasp(spec.anchors, spec.goal, spec.probabilities);
    const TriangleMesh reconstruction = read_surface(args.reconstruction);
    ExecutionContext ctx = ExecutionContext::from_environment();
    engine::RegistrationOptions options;
    options.grid_resolution = args.resolution;
    options.icp.max_iterations = args.max_iterations;
    options.nonrigid = args.nonrigid;
    const engine::RegistrationResult reg = engine::register_meshes(reference, reconstruction, options, ctx);
    const engine::ReconstructionPoint point =
        engine::map_to_reconstruction(reg.registered, choice.reference_vertex, reconstruction);
    const char* hand = choice.hand == engine::Hand::left ? "left" : "right";
    std::printf("regrasp      %s hand at anchor %d (reference vertex %d), expected ln f %.6g\n", hand, choice.anchor,
                choice.reference_vertex, choice.log_objective);
    std::printf("point        reconstruction vertex %d at [% .4f % .4f % .4f] m, %.1f mm from the registered anchor\n",
                point.vertex, point.position.x(), point.position.y(), point.position.z(), point.distance_m * 1e3);
    report["regrasp"] = {{"hand", hand},
                         {"anchor", choice.anchor},
                         {"reference_vertex", choice.reference_vertex},
                         {"expected_log_objective", choice.log_objective},
                         {"reconstruction_vertex", point.vertex},
                         {"position_m", {point.position.x(), point.position.y(), point.position.z()}},
                         {"distance_m", point.distance_m},
                         {"rms_m", reg.rigid.rms_m}};
  }
  if (!args.scan_path.empty()) {
    const engine::IrRefinement r =
        engine::refine_grasp_on_scan(read_scan(args.scan_path, args.scan_spacing_m), {10, args.gripper_opening_m});
    std::printf("ir scan      grasp at %.4f m, edge at %.4f m along the sweep\n", r.grasp_m, r.edge_m);
    report["ir_scan"] = {{"grasp_m", r.grasp_m},
                         {"edge_m", std::isnan(r.edge_m) ? nlohmann::json() : nlohmann::json(r.edge_m)}};
  }
  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    file << report.dump(2) << "\n";
    require(static_cast<bool>(file), ErrorCode::bad_file, "cannot write " + args.json_path);
  }
  return exit_ok;
}

}  // namespace

Command add_regrasp_command(CLI::App& weft) {
  auto args = std::make_shared<RegraspArgs>();
  CLI::App* app = weft.add_subcommand("regrasp", "evaluate a grasp (eq. 3, f > xi) and find the next regrasp point");
  app->add_option("REFERENCE", args->reference, "reference (simulated) mesh with UVs (.ply, .obj)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("RECONSTRUCTION", args->reconstruction, "reconstructed mesh or cloud (.ply, .obj, .pcd)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--spec", args->spec_path,
                  "JSON: anchors (reference vertices), left_target, right_target (anchor indices), sigma_left, "
                  "sigma_right (UV units), probabilities (anchors x anchors), xi")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_flag("--nonrigid", args->nonrigid, "deform the registered reference toward the reconstruction (eqs. 8-13)");
  app->add_option("--resolution", args->resolution, "distance-field grid points per axis")
      ->capture_default_str()
      ->check(CLI::Range(2, 1024));
  app->add_option("--iterations", args->max_iterations, "maximum ICP iterations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--scan", args->scan_path, "IR range sweep, one range in metres per line")->check(CLI::ExistingFile);
  app->add_option("--scan-spacing", args->scan_spacing_m, "metres between sweep samples")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--gripper-opening", args->gripper_opening_m, "gripper opening, metres (the LoG kernel's width)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--json", args->json_path, "also write the report as JSON");
  return {app, [args] { return run_regrasp(*args); }};
}

}  // namespace weft::cli
