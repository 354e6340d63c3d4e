// `weft boundary FRAME [--png OUT.png] [--roi X0,Y0,X1,Y1] [intrinsics]`: the boundary component of a garment's
// opening in one 16-bit depth PNG (seed 004 §IV, k = 1). Prints the graph, the cycles and the chosen one;
// --png draws the edges (dim), the skeleton (grey), the graph's nodes (yellow), the chosen cycle (red) and
// its polygon corners (green). With --camera-pose (the camera_to_world of `weft scene`'s truth.json) it also
// computes the boundary grasp (eqs. 1–5) in that frame, prints it and draws the grasped segment (blue), the
// grasped point (white) and the approach (cyan, 5 cm).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "weft/core/error.hpp"
#include "weft/engine/boundary/boundary_component.hpp"
#include "weft/engine/boundary/boundary_grasp.hpp"
#include "weft/io/image_io.hpp"

namespace weft::cli {
namespace {

struct BoundaryArgs {
  std::string frame;
  std::string png;
  std::vector<int> roi;     // empty: the whole frame
  std::string camera_pose;  // JSON with camera_to_world; empty: no grasp
  double depth_scale_m = 0.001;
  double fx = 525, fy = 525, cx = -1, cy = -1;  // cx, cy < 0: the image centre
};

Image<float> metres_of(const Image<std::uint16_t>& depth, double scale) {
  Image<float> m(depth.width(), depth.height());
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x)
      m.at(x, y) = depth.at(x, y) == 0 ? NAN : static_cast<float>(depth.at(x, y) * scale);
  return m;
}

void paint(Image<std::uint8_t>& rgb, contour::Pixel p, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  if (p.x < 0 || p.y < 0 || p.x >= rgb.width() || p.y >= rgb.height()) return;
  rgb.at(p.x, p.y, 0) = r;
  rgb.at(p.x, p.y, 1) = g;
  rgb.at(p.x, p.y, 2) = b;
}

// The camera_to_world matrix (4 rows of 4) of a JSON file such as truth.json.
Eigen::Isometry3d read_camera_pose(const std::string& path) {
  std::ifstream in(path);
  require(in.good(), ErrorCode::bad_file, "cannot open camera pose " + path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  require(!j.is_discarded() && j.contains("camera_to_world") && j["camera_to_world"].size() == 4, ErrorCode::bad_file,
          path + ": no camera_to_world of 4 rows");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const nlohmann::json& row = j["camera_to_world"][static_cast<std::size_t>(r)];
    require(row.is_array() && row.size() == 4, ErrorCode::bad_file, path + ": camera_to_world rows need 4 numbers");
    for (int c = 0; c < 4; ++c) {
      require(row[static_cast<std::size_t>(c)].is_number(), ErrorCode::bad_file,
              path + ": camera_to_world not numbers");
      m(r, c) = row[static_cast<std::size_t>(c)].get<double>();
    }
  }
  const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
  require((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm() < 1e-3 &&
              m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)),
          ErrorCode::invalid_argument, path + ": camera_to_world is not a rigid transform");
  Eigen::Isometry3d pose;
  pose.matrix() = m;
  return pose;
}

void paint_world_point(Image<std::uint8_t>& rgb, const CameraIntrinsics& camera,
                       const Eigen::Isometry3d& world_to_camera, const Eigen::Vector3d& world, std::uint8_t r,
                       std::uint8_t g, std::uint8_t b) {
  const Eigen::Vector3d p = world_to_camera * world;
  if (p.z() <= 0) return;
  const contour::Pixel px{static_cast<int>(std::lround(camera.fx * p.x() / p.z() + camera.cx)),
                          static_cast<int>(std::lround(camera.fy * p.y() / p.z() + camera.cy))};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) paint(rgb, {px.x + dx, px.y + dy}, r, g, b);
}

void draw_grasp(Image<std::uint8_t>& rgb, const CameraIntrinsics& camera, const Eigen::Isometry3d& camera_to_world,
                const boundary::BoundaryGrasp& g) {
  const Eigen::Isometry3d world_to_camera = camera_to_world.inverse();
  const Eigen::Vector3d held = 0.5 * (g.segment.points.front() + g.segment.points.back());
  for (int i = 0; i <= 20; ++i)
    paint_world_point(rgb, camera, world_to_camera, held + 0.0025 * i * g.approach, 0, 255, 255);
  for (const Eigen::Vector3d& p : g.segment.points) paint_world_point(rgb, camera, world_to_camera, p, 0, 80, 255);
  paint_world_point(rgb, camera, world_to_camera, held, 255, 255, 255);
}

void print_grasp(const boundary::BoundaryGrasp& g) {
  const Eigen::Vector3d held = 0.5 * (g.segment.points.front() + g.segment.points.back());
  std::printf("boundary grasp (world frame, E = %.3f):\n", g.segment.energy);
  std::printf("  grasped point %.3f %.3f %.3f m\n", held.x(), held.y(), held.z());
  std::printf("  position      %.3f %.3f %.3f m (7 cm along the approach)\n", g.position.x(), g.position.y(),
              g.position.z());
  std::printf("  approach      %.3f %.3f %.3f (%.1f deg from the table)\n", g.approach.x(), g.approach.y(),
              g.approach.z(), std::asin(std::abs(g.approach.z())) * 180 / std::numbers::pi);
  std::printf("  orientation   %.3f %.3f %.3f\n", g.orientation.x(), g.orientation.y(), g.orientation.z());
}

Image<std::uint8_t> drawing(const boundary::Detection& d) {
  Image<std::uint8_t> rgb(d.edges.width(), d.edges.height(), 3);
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const std::uint8_t v = d.skeleton.at(x, y) != 0 ? 160 : d.edges.at(x, y) != 0 ? 60 : 0;
      paint(rgb, {x, y}, v, v, v);
    }
  for (const contour::Pixel& n : d.graph.nodes) paint(rgb, n, 255, 220, 0);
  for (const contour::Pixel& p : d.contour) paint(rgb, p, 255, 0, 0);
  for (int i : d.corners) {
    const contour::Pixel c = d.contour[static_cast<std::size_t>(i)];
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) paint(rgb, {c.x + dx, c.y + dy}, 0, 255, 0);
  }
  return rgb;
}

int run_boundary(const BoundaryArgs& args) {
  const Image<std::uint16_t> depth = io::read_depth(args.frame);
  CameraIntrinsics camera{args.fx,
                          args.fy,
                          args.cx < 0 ? (depth.width() - 1) / 2.0 : args.cx,
                          args.cy < 0 ? (depth.height() - 1) / 2.0 : args.cy,
                          depth.width(),
                          depth.height()};
  require(args.roi.empty() || args.roi.size() == 4, ErrorCode::invalid_argument, "--roi takes X0,Y0,X1,Y1");
  const boundary::Roi roi = args.roi.empty() ? boundary::Roi{0, 0, depth.width(), depth.height()}
                                             : boundary::Roi{args.roi[0], args.roi[1], args.roi[2], args.roi[3]};
  const Image<float> metres = metres_of(depth, args.depth_scale_m);
  const boundary::Detection d = boundary::detect(metres.view(), camera, roi, {}, ExecutionContext::from_environment());
  std::printf("%s: %zu nodes, %zu edges (%zu kept), %zu simple cycles\n", args.frame.c_str(), d.graph.nodes.size(),
              d.graph.edges.size(), d.kept_edges.size(), d.search.cycles.size());
  if (d.chosen)
    std::printf("boundary component: %zu px, %.0f %% convex, %zu corners\n", d.contour.size(),
                100 * d.chosen_convex_ratio, d.corners.size());
  else
    std::printf("no boundary component: %s\n", d.failure.c_str());
  for (const Eigen::Vector3d& p : d.polygon_3d) std::printf("  corner %.3f %.3f %.3f m\n", p.x(), p.y(), p.z());
  Image<std::uint8_t> picture = drawing(d);
  if (!args.camera_pose.empty()) {
    const Eigen::Isometry3d camera_to_world = read_camera_pose(args.camera_pose);
    const std::optional<boundary::BoundaryGrasp> g =
        boundary::boundary_grasp_seen(d.polygon_3d, camera_to_world, std::nullopt, {});
    if (g) {
      print_grasp(*g);
      draw_grasp(picture, camera, camera_to_world, *g);
    } else {
      std::printf("no boundary grasp: the boundary is shorter than two segments\n");
    }
  }
  if (!args.png.empty()) io::write_color_png(args.png, picture.view());
  return exit_ok;
}

}  // namespace

Command add_boundary_command(CLI::App& weft) {
  auto args = std::make_shared<BoundaryArgs>();
  CLI::App* app = weft.add_subcommand("boundary", "Boundary component of a garment's opening in a depth PNG");
  app->add_option("FRAME", args->frame, "16-bit depth PNG (0 = no reading)")->required()->check(CLI::ExistingFile);
  app->add_option("--png", args->png, "draw edges, skeleton, graph nodes, chosen cycle and corners here");
  app->add_option("--roi", args->roi, "region of interest X0,Y0,X1,Y1 (default: the whole frame)")->delimiter(',');
  app->add_option("--camera-pose", args->camera_pose, "JSON with camera_to_world (truth.json of weft scene): grasp")
      ->check(CLI::ExistingFile);
  app->add_option("--depth-scale", args->depth_scale_m, "metres per depth unit")->capture_default_str();
  app->add_option("--fx", args->fx, "focal length x, px")->capture_default_str();
  app->add_option("--fy", args->fy, "focal length y, px")->capture_default_str();
  app->add_option("--cx", args->cx, "principal point x, px (default: the image centre)");
  app->add_option("--cy", args->cy, "principal point y, px (default: the image centre)");
  return {app, [args] { return run_boundary(*args); }};
}

}  // namespace weft::cli
