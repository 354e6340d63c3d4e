// The folding stage (garment_folding.hpp): pose estimation, the fold plan, g-folds and their check.
#include "weft/engine/folding/garment_folding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "weft/core/error.hpp"
#include "weft/core/stage_timer.hpp"
#include "weft/engine/folding/fold_plan.hpp"
#include "weft/engine/folding/model_fit.hpp"

namespace weft::engine {
namespace {

// How high above the table a grasp's approach is checked for reach: grasp_from_pile comes down from above
// the point (hw_emul's workcell from 15 cm).
constexpr double grasp_approach_m = 0.15;

using folding::FoldLine;

// One pose estimate: the frame it came from, the garment outline and the model matched to it.
struct PoseEstimate {
  RgbdFrame frame;
  folding::GarmentOutline outline;
  folding::ModelFit fit;
};

// `fitted` cyclically renumbered to lie nearest `predicted`, vertex by vertex: a folded model's rectangle
// matches its contour as well from any corner, and the garment moves little in a fold.
std::vector<Eigen::Vector2d> nearest_rotation(const std::vector<Eigen::Vector2d>& fitted,
                                              const std::vector<Eigen::Vector2d>& predicted) {
  const std::size_t m = fitted.size();
  std::size_t best = 0;
  double least = INFINITY;
  for (std::size_t s = 0; s < m; ++s) {
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i) sum += (fitted[(i + s) % m] - predicted[i]).squaredNorm();
    if (sum < least) least = sum, best = s;
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < m; ++i) out.push_back(fitted[(i + best) % m]);
  return out;
}

class FoldingRun {
 public:
  FoldingRun(GarmentRobot& robot, const folding::TableBackground& table, const FoldingHooks& hooks,
             const FoldingParams& params)
      : robot_(robot), hooks_(hooks), params_(params), table_(table) {}

  void fold(const std::string& type, FoldingOutcome& outcome);  // outcome counts as it goes

 private:
  std::optional<PoseEstimate> estimate(const folding::PolygonModel& model);
  bool g_fold(const std::vector<Eigen::Vector2d>& grasps, const FoldLine& line, const RgbdFrame& frame);
  double table_z(const Eigen::Vector2d& point) const;
  double surface_z(const RgbdFrame& frame, const Eigen::Vector2d& point) const;

  GarmentRobot& robot_;
  const FoldingHooks& hooks_;
  FoldingParams params_;
  const folding::TableBackground& table_;
};

// Seed 002 §VI-A–B, timed as the "folding_pose" perception stage: segmentation, contour, polygon, Algorithm 3.
std::optional<PoseEstimate> FoldingRun::estimate(const folding::PolygonModel& model) {
  PoseEstimate e{hooks_.capture(), {}, {}};
  StageTimer timer(nullptr, "folding_pose");
  e.outline = folding::garment_outline(e.frame, table_.colours, table_.camera, params_.outline);
  if (static_cast<int>(e.outline.polygon.size()) <= model.vertices()) return std::nullopt;
  e.fit = folding::fit_model(e.outline.polygon, model);
  hooks_.perception_ms("folding_pose", timer.stop());
  return e;
}

// The table plane's height (world z) under `point`.
double FoldingRun::table_z(const Eigen::Vector2d& point) const {
  const Eigen::Vector3d n = table_.camera.pose.linear() *
                            Eigen::Vector3d(table_.camera.plane.nx, table_.camera.plane.ny, table_.camera.plane.nz);
  const double d = table_.camera.plane.d - n.dot(table_.camera.pose.translation());
  return -(d + n.x() * point.x() + n.y() * point.y()) / n.z();
}

// The cloth's top under `point` as the frame sees it (world z): the highest reading of a 5 × 5 window, or
// the table where nothing is seen.
double FoldingRun::surface_z(const RgbdFrame& frame, const Eigen::Vector2d& point) const {
  const OrganizedCloud cloud = to_cloud(frame.depth);
  const Eigen::Vector2d px = folding::table_pixel(table_.camera, point);
  const int u0 = static_cast<int>(std::lround(px.x())), v0 = static_cast<int>(std::lround(px.y()));
  double highest = -INFINITY;
  for (int v = v0 - 2; v <= v0 + 2; ++v) {
    for (int u = u0 - 2; u <= u0 + 2; ++u) {
      if (u < 0 || v < 0 || u >= cloud.width() || v >= cloud.height() || !std::isfinite(cloud.z.at(u, v))) continue;
      highest = std::max(
          highest, (table_.camera.pose * Eigen::Vector3d(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v))).z());
    }
  }
  return std::isfinite(highest) ? highest : table_z(point);
}

// Seed 002 §VI-C: grasp the flap's far vertices (one arm each, the left arm the one further to −x), carry
// them along the triangle to their mirror images (as far as the arms reach), let go just above the cloth and
// rise while it settles. True when a gripper held cloth, so the fold was tried.
bool FoldingRun::g_fold(const std::vector<Eigen::Vector2d>& grasps, const FoldLine& line, const RgbdFrame& frame) {
  std::vector<Eigen::Vector2d> order = grasps;
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  const Eigen::Vector2d d = line.direction.normalized();
  const double yaw = std::atan2(d.y(), d.x());  // the jaws close along the fold line, across the flap's edge
  const auto inset = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(p + params_.grasp_inset_m * (folding::mirror(line, p) - p).normalized());
  };
  // Arm k takes order[k] (the left arm the grasp further to −x), unless the other way round reaches more of
  // the grasps, then of their mirror images: a T-shirt's side fold has both grasps on one side. (A grasp out
  // of reach leaves its part of the flap behind; a mirror image out of reach only stops the fold short.)
  if (order.size() == 2) {
    const auto reaches = [&](int arm, const Eigen::Vector2d& p) {
      const Eigen::Vector2d at = inset(p), end = folding::mirror(line, at);
      const Arm& a = robot_.arm(arm);
      const bool grasp = a.reachable(pointing_down({at.x(), at.y(), table_z(at)}, yaw)) &&
                         a.reachable(pointing_down({at.x(), at.y(), table_z(at) + grasp_approach_m}, yaw));
      return 2 * int{grasp} + int{a.reachable(pointing_down({end.x(), end.y(), table_z(end)}, yaw))};
    };
    if (reaches(0, order[1]) + reaches(1, order[0]) > reaches(0, order[0]) + reaches(1, order[1]))
      std::swap(order[0], order[1]);
  }
  bool held = false;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int arm = order.size() == 1 ? (order[k].x() < 0 ? 0 : 1) : static_cast<int>(k);
    const Eigen::Vector2d at = inset(order[k]);
    // The fingertips go down to the table, so the jaws close on every layer of the flap (a folded stack
    // too): holding the top layer alone pulls it off the layers under it. The flap is carried as high above
    // the table as it is thick and grasp_lift_m more, so it lands on the part that stays (a stack as thick)
    // instead of being pushed into it, which drags the whole stack along.
    const double table = table_z(at), thickness = std::max(0.0, surface_z(frame, at) - table);
    try {
      const bool got = robot_.grasp_from_pile(arm, {at.x(), at.y(), table}, yaw, params_.grasp_lift_m + thickness);
      hooks_.event(std::string("fold grasp with arm ") + std::to_string(arm) +
                   (got ? ": holds cloth" : ": nothing between the jaws"));
      if (!got) robot_.gripper(arm).open();
      held |= got;
    } catch (const Error& e) {
      hooks_.event("fold grasp with arm " + std::to_string(arm) + " skipped (" + e.what() + ")");
      if (robot_.gripper(arm).holding()) robot_.gripper(arm).open();
    }
  }
  if (held) {
    try {
      robot_.fold(line.point, line.direction);
    } catch (const Error& e) {  // the flap stops where the arms could still go; the check looks at what it did
      if (e.code() == ErrorCode::device_failure) throw;
      hooks_.event(std::string("g-fold stopped short (") + e.what() + "): the flap is let go where it is");
    }
  }
  for (int a = 0; a < robot_.arm_count(); ++a) {
    if (!robot_.gripper(a).holding()) continue;
    robot_.gripper(a).open();
    Eigen::Isometry3d up = robot_.arm(a).tool_pose();
    up.translation().z() += params_.release_rise_m;
    try {
      robot_.arm(a).move_to(up, params_.rise_s);
    } catch (const Error&) {  // it stays where it let go; the cloth settles all the same
    }
  }
  return held;
}

void FoldingRun::fold(const std::string& type, FoldingOutcome& outcome) {
  const folding::PolygonModel model = folding::polygon_model(type);
  std::optional<PoseEstimate> pose = estimate(model);
  if (!pose) {
    hooks_.event("folding: no garment contour on the table");
    return;
  }
  std::vector<FoldLine> lines = folding::fold_lines(model, pose->fit);
  outcome.planned = static_cast<int>(lines.size());
  hooks_.event("folding pose: " + type + " model matched to a " + std::to_string(pose->outline.polygon.size()) +
               "-point contour, cost " + std::to_string(pose->fit.cost).substr(0, 6));
  std::vector<Eigen::Vector2d> shape = pose->fit.vertices;  // the current model's vertices on the table
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string name = "fold " + std::to_string(k + 1);
    const std::vector<Eigen::Vector2d> grasps = folding::fold_grasps(shape, lines[k]);
    const std::vector<Eigen::Vector2d> predicted = folding::fold_polygon(shape, lines[k]);
    if (grasps.empty() || predicted.size() < 3) {
      hooks_.event(name + " skipped: the model has nothing on the flap's side");
      continue;
    }
    bool done = false;
    hooks_.robot_stage("robot_fold", [&] { done = g_fold(grasps, lines[k], pose->frame); });
    outcome.attempted += done;
    std::vector<std::string> names;
    for (std::size_t v = 0; v < predicted.size(); ++v) {
      std::string vertex = "v";  // (appended, not "v" + …: GCC 12 warns falsely on that, -Wrestrict)
      names.push_back(vertex += std::to_string(v + 1));
    }
    const folding::PolygonModel folded =
        folding::model_from_shape(type + " folded " + std::to_string(k + 1), names, predicted, model.angle_sd_rad[0],
                                  model.length_sd[0] / model.length_mean[0]);
    std::optional<PoseEstimate> after = estimate(folded);
    // Seed 002 §VI-C checks the folded garment "in order to deal with various translations and rotations
    // of the garment caused by its manipulation": the folded shape is compared where its match puts it,
    // moved to where it overlaps the region most (fold_check.hpp).
    folding::FoldCheck check;
    if (after) {
      const Eigen::Isometry2d matched =
          folding::rigid_alignment(predicted, nearest_rotation(after->fit.vertices, predicted));
      check = folding::check_fold(after->outline.mask.view(), predicted, matched, table_.camera, params_.check);
    }
    const Eigen::Isometry2d& moved = check.motion;
    const double iou = check.overlap;
    const bool confirmed = done && iou >= params_.min_overlap;
    outcome.succeeded += confirmed;
    hooks_.event(name + ": garment region against the folded model IoU " + std::to_string(iou).substr(0, 5) +
                 " (the garment moved " +
                 std::to_string(static_cast<int>(std::lround(1000 * moved.translation().norm()))) + " mm, turned " +
                 std::to_string(static_cast<int>(
                     std::lround(std::atan2(moved.linear()(1, 0), moved.linear()(0, 0)) * 180 / std::numbers::pi))) +
                 "°)" +
                 (confirmed ? ": folded"
                  : done    ? ": not folded as planned"
                            : ": not carried out"));
    if (!after) break;
    for (std::size_t j = k + 1; j < lines.size(); ++j)
      lines[j] = folding::transformed(lines[j], moved);  // the plan moves with the garment
    // A confirmed fold has the predicted shape where the check placed it; the match's own vertices can sit
    // centimetres along the edges of a folded rectangle, and the next fold grasps at them.
    if (confirmed) {
      shape = predicted;
      for (auto& p : shape) p = moved * p;
    } else {
      shape = after->fit.vertices;
    }
    pose = std::move(after);
  }
}

}  // namespace

FoldingOutcome fold_laid_garment(GarmentRobot& robot, const std::string& garment_type,
                                 const folding::TableBackground& table, const FoldingHooks& hooks,
                                 const FoldingParams& params) {
  require(hooks.capture && hooks.event && hooks.robot_stage && hooks.perception_ms, ErrorCode::invalid_argument,
          "folding: every hook is needed");
  require(params.min_overlap > 0 && params.min_overlap <= 1 && params.grasp_inset_m >= 0 && params.grasp_lift_m > 0,
          ErrorCode::invalid_argument, "folding: overlap in (0, 1], inset ≥ 0 and lift > 0");
  try {
    folding::polygon_model(garment_type);
  } catch (const Error&) {
    hooks.event("folding: no polygonal model of garment type '" + garment_type + "'");
    return {};
  }
  FoldingOutcome outcome;
  try {
    FoldingRun run(robot, table, hooks, params);
    run.fold(garment_type, outcome);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::device_failure) throw;  // the camera, after the loop's retries: the loop's to handle
    hooks.event(std::string("folding stopped: ") + e.what());  // e.g. a contour no model fits
  }
  return outcome;
}

}  // namespace weft::engine
