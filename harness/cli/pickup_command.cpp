// `weft pickup FRAME [--png OUT.png] [--rgb RGB.png] [--backend B] [--threads N]`: the grasp selection of
// seed 002 §III on one 16-bit depth PNG (millimetres; Kinect intrinsics): table plane, ridges, segments
// and the ranked, reachable grasps, printed, and drawn with --png.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "weft/harness/common/pickup_overlay.hpp"
#include "weft/io/image_io.hpp"

namespace weft::cli {
namespace {

struct PickupArgs {
  std::string frame;
  std::string png;
  std::string rgb;
  std::string backend = "best";
  int threads = 0;
};

// Grey levels of the RGB image (mean of the three planes) as the texture to segment.
Image<float> grey_of(const Image<std::uint8_t>& rgb) {
  Image<float> grey(rgb.width(), rgb.height());
  for (int y = 0; y < rgb.height(); ++y) {
    for (int x = 0; x < rgb.width(); ++x) {
      grey.at(x, y) = (static_cast<float>(rgb.at(x, y, 0)) + rgb.at(x, y, 1) + rgb.at(x, y, 2)) / 3.0f;
    }
  }
  return grey;
}

engine::DepthFrame read_frame(const std::string& path) {
  engine::DepthFrame frame;
  frame.depth = io::read_depth(path);
  frame.camera.width = frame.depth.width();
  frame.camera.height = frame.depth.height();
  frame.camera.cx = frame.depth.width() / 2.0;
  frame.camera.cy = frame.depth.height() / 2.0;
  return frame;
}

void print_selection(const engine::PileGraspSelection& s, double ms) {
  std::printf("table plane: n = (%.4f, %.4f, %.4f), %.3f m from the camera, %d inliers\n", s.table.nx, s.table.ny,
              s.table.nz, s.table.d, s.table.inliers);
  std::printf("ridge points: %zu after pruning; %d segments; %zu reachable grasps (%d outside the workspace box)\n",
              s.points.size(), s.segments.count, s.grasps.size(), s.unreachable);
  for (std::size_t i = 0; i < std::min<std::size_t>(5, s.grasps.size()); ++i) {
    const engine::GraspCandidate& c = s.grasps[i].candidate;
    std::printf("  #%zu (%d, %d) region %d: height %.1f mm, contact %.1f mm, volume %.1f cm3, sigma %.1f px\n", i + 1,
                c.point.x, c.point.y, s.grasps[i].region, 1000 * c.height_m, 1000 * c.contact_height_m,
                1e6 * c.volume_m3, c.point.sigma);
  }
  std::printf("selection: %.1f ms\n", ms);
}

int run_pickup(const PickupArgs& args) {
  const engine::DepthFrame frame = read_frame(args.frame);
  ExecutionContext ctx = ExecutionContext::from_environment();
  if (args.backend != "best" || !ctx.backend) ctx.backend = parse_backend(args.backend);
  if (args.threads > 0) ctx.threads = args.threads;
  const Image<float> texture = args.rgb.empty() ? Image<float>() : grey_of(io::read_color(args.rgb));
  const engine::PileGraspParams params;
  const auto start = std::chrono::steady_clock::now();
  const engine::PileGraspSelection s = engine::select_pile_grasps(frame, texture.view(), params, ctx);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  print_selection(s, ms);
  if (!args.png.empty()) {
    harness::write_pickup_overlay(args.png, s, params.graspability.gripper,
                                  static_cast<float>(s.table.d / frame.camera.fx));
    std::printf("wrote %s\n", args.png.c_str());
  }
  return exit_ok;
}

}  // namespace

Command add_pickup_command(CLI::App& weft) {
  auto args = std::make_shared<PickupArgs>();
  CLI::App* app =
      weft.add_subcommand("pickup", "grasp points on a pile of garments from a 16-bit depth PNG (seed 002 §III)");
  app->add_option("FRAME", args->frame, "16-bit depth PNG in millimetres (0 = no reading)")
      ->required()
      ->check(CLI::ExistingFile);
  app->add_option("--png", args->png, "write the ridges, segments and ranked grasps to this PNG");
  app->add_option("--rgb", args->rgb, "colour image of the same frame, segmented instead of the height map")
      ->check(CLI::ExistingFile);
  app->add_option("--backend", args->backend, "ridge filter backend: reference|simd|opencl|best")
      ->capture_default_str();
  app->add_option("--threads", args->threads, "threads for the simd backend (0: every core)")
      ->check(CLI::NonNegativeNumber);
  return {app, [args] { return run_pickup(*args); }};
}

}  // namespace weft::cli
