// The robot loop of seed 002 §VII for one garment (robot_loop.hpp): one object per run keeps the robot,
// the clock spans and the event log; each stage is a short member function.
#include "weft/engine/tasks/robot_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "weft/core/error.hpp"
#include "weft/core/stage_timer.hpp"
#include "weft/core/trace.hpp"
#include "weft/engine/folding/garment_folding.hpp"
#include "weft/engine/perception/surface_normal.hpp"
#include "weft/engine/perception/table_plane.hpp"
#include "weft/engine/recognition/arf_inference.hpp"
#include "weft/engine/recognition/hanging_view.hpp"
#include "weft/engine/spreading/table_contour.hpp"
#include "weft/engine/tasks/frame_capture.hpp"

namespace weft::engine {
namespace {
// A regrasp without a pose estimate closes the jaws along the view camera's axis, across a sheet facing it.
constexpr double jaws_across_sheet_rad = std::numbers::pi / 2;
// The seen cloth within this of a regrasp's target gives the sheet's normal there: the jaws' 8 cm opening.
constexpr float sheet_patch_m = 0.04f;
constexpr double retry_spacing_m = 0.03;  // a retry grasps at least this far from every point already tried

std::string centimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", m * 100);
  return text;
}

// Where a pick grasps (world) and the jaws' yaw.
struct PickTarget {
  Eigen::Vector3d point;
  double jaw_yaw_rad = 0;
};

// One look at the laid garment against its type's template (Algorithm 2), with the wall time of each part.
struct LaidLook {
  SpreadingPlan plan;
  double contour_ms = 0, plan_ms = 0;
};

bool near_any(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points, double radius) {
  return std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& q) { return (q - p).norm() < radius; });
}

// The garment type a class names: "tshirt" of "tshirt/sleeve".
// Why picking from the pile failed, from the attempts made (each try_pick) out of `max_attempts`.
std::string pick_failure(int attempts, int max_attempts) {
  if (attempts == 0) return "the pile gave no grasp candidate";
  if (attempts < max_attempts)
    return "no candidate came up in " + std::to_string(attempts) + " attempts, and no untried one was left";
  return "no candidate came up within " + std::to_string(attempts) + " attempts";
}

std::string type_of(const std::string& garment_class) { return garment_class.substr(0, garment_class.find('/')); }

std::string table_point(const Eigen::Vector2d& p) {
  return "(" + centimetres(p.x()) + ", " + centimetres(p.y()) + ") cm";
}

class LoopRun {
 public:
  LoopRun(GarmentRobot& robot, const GarmentKnowledge& knowledge, const RobotLoopParams& params,
          const ExecutionContext& ctx)
      : robot_(robot), knowledge_(knowledge), params_(params), ctx_(ctx), area_(robot.folding_area()) {
    folding_.outline.area = area_;  // the garment is laid there; what lies elsewhere is the pile
  }

  RobotLoopResult run();
  RobotLoopResult stages();

 private:
  void event(const std::string& what) { result_.events.push_back({robot_.clock().now_s(), what}); }
  void judge(const std::string& stage, bool passed, const std::string& reason = {});
  void robot_stage(const std::string& stage, const std::function<void()>& motions);
  RgbdFrame capture() { return capture(robot_.table_camera()); }
  RgbdFrame capture(RgbdCamera& camera);
  bool pick_from_pile();
  bool pick_laid_garment();
  bool pick_dropped_garment();
  void learn_table();
  bool pick(const std::function<std::optional<PickTarget>(const RgbdFrame&, const std::vector<Eigen::Vector3d>&)>&
                untried_target);
  std::optional<PickTarget> pile_target(const RgbdFrame& frame, const std::vector<Eigen::Vector3d>& tried);
  std::optional<PickTarget> highest_laid_point(const RgbdFrame& frame, const std::vector<Eigen::Vector3d>& tried);
  std::vector<RankedGrasp> pile_grasps(const DepthFrame& frame);
  Eigen::Vector3d grasp_point(const RankedGrasp& grasp, const OrganizedCloud& cloud);
  bool try_pick(const Eigen::Vector3d& point, double jaw_yaw_rad, const DepthFrame& before, int attempt);
  bool regrasp_lowest();
  bool find_and_regrasp();
  void turn(int arm, double angle_rad);
  // `estimate` and `cloth` are in the frame of the camera at `camera`.
  bool regrasp_near(int arm, const Eigen::Vector3f& estimate, const std::vector<Eigen::Vector3f>& cloth,
                    const Eigen::Isometry3d& camera, const std::string& what, double below_m = 0,
                    double jaw_yaw_rad = jaws_across_sheet_rad);
  std::optional<ArfEstimate> look(int arm, const ArfModel& model, const arf::ValidForest& forest,
                                  std::vector<Eigen::Vector3f>& start_cloth);
  double jaw_yaw(const Eigen::Vector3f& pose);
  HangingView held_view(const DepthFrame& frame, const Eigen::Isometry3d& camera, int arm);
  bool lay_flat();
  Contour2 laid_contour(const RgbdFrame& frame);
  std::optional<LaidLook> look_at_laid(const Contour2& templ);
  std::optional<double> laid_deformation();
  StageVerdict spread();
  std::optional<SpreadingStroke> spreading_analysis(const Contour2& templ, int step);
  StageVerdict fold(const std::string& garment_type);
  bool holding_both() { return robot_.gripper(0).holding() && robot_.gripper(1).holding(); }
  void let_go();

  GarmentRobot& robot_;
  const GarmentKnowledge& knowledge_;
  RobotLoopParams params_;
  ExecutionContext ctx_;
  RobotLoopResult result_;
  std::string stage_ = "pick_up";  // the stage running, which a camera that fails for good fails
  TablePlane table_;
  // The table without the laid garment, learned just before laying it: the laid garment is seen by its colour
  // against it (the unfolding check, spreading, folding). None when it could not be learned.
  std::optional<folding::TableBackground> table_background_;
  std::optional<LaidLook> laid_look_;  // the unfolding check's look at the last lay: spreading's first
  FoldingParams folding_;              // its outline's area is the folding area
  Eigen::AlignedBox2d area_;           // the robot's folding area, where the garment is laid
  int other_arm() const { return params_.pick_arm == 0 ? 1 : 0; }
};

// A stage judged again (after a restart) keeps its place in the order and takes the new verdict.
void LoopRun::judge(const std::string& stage, bool passed, const std::string& reason) {
  if (!passed) event("stage " + stage + " failed: " + reason);
  for (StageVerdict& v : result_.verdicts) {
    if (v.stage == stage) {
      v = {stage, passed, reason};
      return;
    }
  }
  result_.verdicts.push_back({stage, passed, reason});
}

void LoopRun::robot_stage(const std::string& stage, const std::function<void()>& motions) {
  const trace::Scope scope(stage, "robot");
  const std::size_t first = robot_.clock().log().size();
  motions();
  result_.spans.push_back({stage, first, robot_.clock().log().size()});
}

RgbdFrame LoopRun::capture(RgbdCamera& camera) {
  return capture_with_retries(camera, params_.max_frame_retries, [&](const std::string& why) {
    ++result_.frames_dropped;
    event("dropped frame (" + why + "): captured again");
  });
}

void LoopRun::let_go() {
  for (int a = 0; a < 2; ++a) {
    if (robot_.gripper(a).holding()) robot_.gripper(a).open();
  }
}

// Seed 002 §III-D: grasp, lift, and compare the depth image with the one before; a change under the
// threshold (the garment did not come up, or slipped out) or an empty gripper means the next candidate.
bool LoopRun::try_pick(const Eigen::Vector3d& point, double jaw_yaw_rad, const DepthFrame& before, int attempt) {
  ++result_.pick_attempts;
  bool held = false;
  // A motion that failed (an IK failure) is planned again from where the arm stopped, at most
  // max_motion_retries times, before the candidate is given up: the failure may be the solver's, not the pose's.
  for (int motion = 0;; ++motion) {
    try {
      held = robot_.grasp_from_pile(params_.pick_arm, point, jaw_yaw_rad, params_.lift_m);
      break;
    } catch (const Error& e) {
      ++result_.ik_interruptions;
      let_go();
      const bool again = motion < params_.max_motion_retries;
      event("pick attempt " + std::to_string(attempt) + ": motion failed (" + e.what() + ")" +
            (again ? ", tried again" : ", candidate skipped"));
      if (!again) return false;
    }
  }
  const RgbdFrame after = capture();
  StageTimer check_timer(&result_.perception_ms["grasp_check"], "grasp_check");
  const double change =
      mean_depth_change_m(before.depth.view(), after.depth.depth.view(), params_.grasp_check.depth_scale_m);
  check_timer.stop();
  const bool picked = held && change >= params_.grasp_check.min_mean_change_m;
  event("pick attempt " + std::to_string(attempt) + ": mean depth change " +
        std::to_string(change * 1000).substr(0, 5) + " mm, gripper " + (held ? "holds cloth" : "empty") +
        (picked ? ": picked" : ": not picked, next candidate"));
  if (!picked) let_go();
  return picked;
}

// Each attempt looks afresh: a failed grasp and its lift disturb the cloth, so grasps planned on the first
// capture would close on cloth that has moved, and the depth check would compare against a scene that no
// longer exists. `untried_target` gives the attempt's grasp, away from the points already tried.
bool LoopRun::pick(
    const std::function<std::optional<PickTarget>(const RgbdFrame&, const std::vector<Eigen::Vector3d>&)>&
        untried_target) {
  std::vector<Eigen::Vector3d> tried;
  bool picked = false;
  robot_stage("robot_grasp_from_pile", [&] {
    for (int attempt = 1; attempt <= 1 + params_.grasp_check.max_retries && !picked; ++attempt) {
      const RgbdFrame before = capture();
      const std::optional<PickTarget> target = untried_target(before, tried);
      if (!target) {
        event("pick attempt " + std::to_string(attempt) + ": no untried grasp candidate left");
        break;
      }
      tried.push_back(target->point);
      picked = try_pick(target->point, target->jaw_yaw_rad, before.depth, attempt);
    }
  });
  return picked;
}

bool LoopRun::pick_from_pile() {
  return pick([&](const RgbdFrame& frame, const auto& tried) { return pile_target(frame, tried); });
}

// An unfolding restarted (seed 002 §VIII): the laid garment is picked up again from the folding area where it
// stands highest, seen by colour as laid_contour sees it (a garment laid nearly flat has no ridge for §III's
// candidates).
bool LoopRun::pick_laid_garment() {
  return pick([&](const RgbdFrame& frame, const auto& tried) { return highest_laid_point(frame, tried); });
}

// The best-ranked of §III's pile grasps not near a point tried, the jaws across its fold: along the ridge's
// normal, taken from the image (y down) to the table (y away from the table camera, which looks down at it).
std::optional<PickTarget> LoopRun::pile_target(const RgbdFrame& frame, const std::vector<Eigen::Vector3d>& tried) {
  const std::vector<RankedGrasp> grasps = pile_grasps(frame.depth);
  const OrganizedCloud cloud = to_cloud(frame.depth);
  for (const RankedGrasp& g : grasps) {
    const Eigen::Vector3d w = grasp_point(g, cloud);
    if (!near_any(w, tried, retry_spacing_m))
      return PickTarget{w, std::atan2(-g.candidate.point.normal_y, g.candidate.point.normal_x)};
  }
  return std::nullopt;
}

std::optional<PickTarget> LoopRun::highest_laid_point(const RgbdFrame& frame,
                                                      const std::vector<Eigen::Vector3d>& tried) {
  const Image<std::uint8_t> mask =
      folding::garment_mask(frame, table_background_->colours, table_background_->camera, folding_.outline);
  const OrganizedCloud cloud = to_cloud(frame.depth);
  const Eigen::Isometry3d camera = robot_.table_camera_pose();
  std::optional<PickTarget> top;
  for (int y = 0; y < cloud.height(); ++y) {
    for (int x = 0; x < cloud.width(); ++x) {
      if (mask.at(x, y) == 0) continue;
      const Eigen::Vector3d w = camera * Eigen::Vector3d(cloud.x.at(x, y), cloud.y.at(x, y), cloud.z.at(x, y));
      if (w.allFinite() && (!top || w.z() > top->point.z()) && !near_any(w, tried, retry_spacing_m))
        top = PickTarget{w, jaws_across_sheet_rad};
    }
  }
  return top;
}

// A garment lost in the air falls below the viewing point, on the folding area: it is picked up there,
// seen by colour as a laid one is, and from the pile when nothing lies there.
bool LoopRun::pick_dropped_garment() {
  if (table_background_ && pick_laid_garment()) return true;
  event("nothing picked up on the folding area: the pile again");
  return pick_from_pile();
}

// The table's colours on the empty folding area, against which a garment lying there is seen.
void LoopRun::learn_table() {
  table_background_.reset();
  try {
    table_background_ = folding::learn_table_background(capture(), robot_.table_camera_pose(), folding_.outline,
                                                        folding_.background_components);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::device_failure) throw;
    event(std::string("the table's colours could not be learned (") + e.what() + ")");
  }
}

// Seed 002 §III's grasp candidates on the pile, reachable by the pick arm's inverse kinematics.
std::vector<RankedGrasp> LoopRun::pile_grasps(const DepthFrame& frame) {
  const Eigen::Isometry3d camera = robot_.table_camera_pose();
  Arm& arm = robot_.arm(params_.pick_arm);
  PileGraspParams pickup = params_.pickup;
  // Seed 002 §III-B's reachability: the arm's inverse kinematics at the grasp pose, not a workspace box.
  pickup.reachable = [&](const Eigen::Vector3f& p) {
    return arm.reachable(pointing_down(camera * p.cast<double>(), 0.0));
  };
  StageTimer selection_timer(&result_.perception_ms["pile_grasp_point"], "pile_grasp_point");
  const Image<float> grey;
  const PileGraspSelection selection = select_pile_grasps(frame, grey.view(), pickup, ctx_);
  selection_timer.stop();
  table_ = selection.table;
  result_.unreachable += selection.unreachable;
  event("pile: " + std::to_string(selection.grasps.size()) + " reachable grasp candidates, " +
        std::to_string(selection.unreachable) + " rejected by inverse kinematics");
  return selection.grasps;
}

Eigen::Vector3d LoopRun::grasp_point(const RankedGrasp& grasp, const OrganizedCloud& cloud) {
  const int u = grasp.candidate.point.x, v = grasp.candidate.point.y;
  return robot_.table_camera_pose() * Eigen::Vector3d(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v));
}

// The table plane, fitted in the table camera's frame, in the frame of a camera at `camera` (both → world).
TablePlane plane_in(const TablePlane& table, const Eigen::Isometry3d& table_camera, const Eigen::Isometry3d& camera) {
  const Eigen::Isometry3f to_table = (table_camera.inverse() * camera).cast<float>();
  const Eigen::Vector3f n(table.nx, table.ny, table.nz);
  const Eigen::Vector3f nv = to_table.linear().transpose() * n;
  TablePlane out = table;
  out.nx = nv.x(), out.ny = nv.y(), out.nz = nv.z();
  out.d = n.dot(to_table.translation()) + table.d;
  return out;
}

// The garment hanging from `arm` in a frame of the camera at `camera`.
HangingView LoopRun::held_view(const DepthFrame& frame, const Eigen::Isometry3d& camera, int arm) {
  const TablePlane table = plane_in(table_, robot_.table_camera_pose(), camera);
  const Eigen::Vector3f gripper = (camera.inverse() * robot_.arm(arm).tool_pose().translation()).cast<float>();
  return hanging_view(frame, table, gripper);
}

// Seed 002 §IV, Fig. 1b: the other arm regrasps the hanging garment's lowest point and the pick arm lets go,
// so that the garment hangs from one of its possible lowest points, which are the forest's classes.
bool LoopRun::regrasp_lowest() {
  // Held up before the view camera, where the forest's training views were taken, so that it hangs free
  // and its lowest point is seen.
  const Eigen::Vector3d hold = robot_.viewing_point();
  try {
    robot_.hold_up(params_.pick_arm, hold);
    event("held up at the viewing point " + table_point(hold.head<2>()) + ", " + centimetres(hold.z()) +
          " cm above the table");
  } catch (const Error& e) {
    ++result_.ik_interruptions;
    event(std::string("hold up interrupted (") + e.what() + ")");
    return false;
  }
  const RgbdFrame frame = capture(robot_.view_camera());
  const Eigen::Isometry3d camera = robot_.view_camera_pose();
  const HangingView view = held_view(frame.depth, camera, params_.pick_arm);
  if (view.cloth.empty()) {
    event("lowest point: the held garment is not in view");
    return false;
  }
  const auto world_z = [&](const Eigen::Vector3f& p) { return (camera * p.cast<double>()).z(); };
  const auto lowest = std::min_element(view.cloth.begin(), view.cloth.end(),
                                       [&](const auto& a, const auto& b) { return world_z(a) < world_z(b); });
  if (!regrasp_near(other_arm(), *lowest, view.cloth, camera, "the lowest point", lowest_point_reach_m)) return false;
  try {
    robot_.hand_over(params_.pick_arm, other_arm(), hold);
    event("hand over: the garment hangs from its lowest point at the viewing point");
  } catch (const Error& e) {
    ++result_.ik_interruptions;
    event(std::string("hand over interrupted (") + e.what() + ")");
  }
  return robot_.gripper(other_arm()).holding() && !robot_.gripper(params_.pick_arm).holding();
}

// Seed 002 §IV-C, Algorithm 1: `forest` asks for viewpoints (rotations of the garment `arm` holds about the
// gripper axis) and estimates the class, the desired grasp point g and the pose p in the start view's
// camera frame; the garment is turned back to the start view, and `start_cloth` receives its points there.
// Nothing when a view could not be taken.
std::optional<ArfEstimate> LoopRun::look(int arm, const ArfModel& model, const arf::ValidForest& forest,
                                         std::vector<Eigen::Vector3f>& start_cloth) {
  const double step = 2 * std::numbers::pi / forest.viewpoints();
  const Eigen::Isometry3d camera = robot_.view_camera_pose();
  std::map<int, HangingView> views;
  int at = 0;  // the relative viewpoint the garment is turned to
  double emulation_ms = 0;
  const ArfViewSource source = [&](int k) {
    StageTimer emulation_timer(nullptr, "arf_view_emulation", "emulation");
    turn(arm, std::remainder(k * step, 2 * std::numbers::pi) - std::remainder(at * step, 2 * std::numbers::pi));
    at = k;
    const RgbdFrame frame = capture(robot_.view_camera());
    emulation_ms += emulation_timer.stop();
    views[k] = held_view(frame.depth, camera, arm);
    if (views[k].box.width == 0) throw Error(ErrorCode::invalid_argument, "the held garment is not in view");
    return arf::ViewInput{views[k].channels.view(), views[k].box};
  };
  StageTimer views_timer(nullptr, "arf_unfolding");
  ArfEstimate estimate;
  try {
    estimate = infer_active(model, forest, source, robot_.view_camera().intrinsics(), ctx_);
  } catch (const Error& e) {  // a view the robot could not turn to, or one without the garment
    ++result_.ik_interruptions;
    event(std::string("views interrupted (") + e.what() + ")");
    return std::nullopt;
  }
  const double per_view = (views_timer.stop() - emulation_ms) / std::max(1, estimate.views);
  for (int v = 0; v < estimate.views; ++v) result_.perception_ms["arf_unfolding_view"].push_back(per_view);
  result_.views += estimate.views;
  turn(arm, -std::remainder(at * step, 2 * std::numbers::pi));  // back to the start view, where g was estimated
  start_cloth = std::move(views.at(0).cloth);
  return estimate;
}

// The jaws close across the sheet at the desired point: p lies in the surface plane, parallel to the ground
// (seed 002 §IV, Fig. 3a), so the closing direction is p turned a quarter about the vertical.
double LoopRun::jaw_yaw(const Eigen::Vector3f& pose) {
  const Eigen::Vector3d p = robot_.view_camera_pose().linear() * pose.cast<double>();
  return std::atan2(p.y(), p.x()) + std::numbers::pi / 2;
}

// Seed 002 §IV, Fig. 1b–d: the lowest point regrasped, the first forest classifies the garment and finds the
// first desired point, which the pick arm grasps; the other arm lets go of the lowest point, the garment is
// held up again, and the second forest finds the second desired point, which the other arm grasps.
bool LoopRun::find_and_regrasp() {
  bool regrasped = false;
  robot_stage("robot_two_grasp_points", [&] {
    if (!regrasp_lowest()) return;
    std::vector<Eigen::Vector3f> cloth;
    const Eigen::Isometry3d camera = robot_.view_camera_pose();
    const std::optional<ArfEstimate> first = look(other_arm(), *knowledge_.model, *knowledge_.forest, cloth);
    if (!first) return;
    result_.garment_class = knowledge_.class_names.at(static_cast<std::size_t>(first->garment_class));
    event("ARF: " + std::to_string(first->views) + " views, class " + result_.garment_class);
    if (!regrasp_near(params_.pick_arm, first->grasp, cloth, camera, "the first desired point", 0,
                      jaw_yaw(first->pose)))
      return;
    try {
      robot_.hand_over(other_arm(), params_.pick_arm, robot_.viewing_point());
      event("hand over: the garment hangs from its first desired point at the viewing point");
    } catch (const Error& e) {
      ++result_.ik_interruptions;
      event(std::string("hand over interrupted (") + e.what() + ")");
      return;
    }
    const std::optional<ArfEstimate> second =
        look(params_.pick_arm, *knowledge_.second_model, *knowledge_.second_forest, cloth);
    if (!second) return;
    event("ARF (second desired point): " + std::to_string(second->views) + " views");
    regrasped =
        regrasp_near(other_arm(), second->grasp, cloth, camera, "the second desired point", 0, jaw_yaw(second->pose));
  });
  return regrasped;
}

// Turns the held garment by `angle_rad`, or the other way round when the wrist joint's limits forbid it.
void LoopRun::turn(int arm, double angle_rad) {
  try {
    robot_.rotate_for_viewpoint(arm, angle_rad);
  } catch (const Error&) {
    robot_.rotate_for_viewpoint(arm, angle_rad - std::copysign(2 * std::numbers::pi, angle_rad));
  }
}

// `arm` regrasps at the point (camera frame) snapped to the nearest seen cloth point, the fingertips
// `below_m` under it; when it cannot get there (IK) or closes on nothing, the next cloth points in order of
// distance are candidates. The jaws close across the sheet: along the normal of the cloth seen around the
// candidate, made horizontal (p of §IV lies in that surface plane, so this is p turned a quarter); the
// given yaw serves where the patch lies nearly flat.
bool LoopRun::regrasp_near(int arm, const Eigen::Vector3f& estimate, const std::vector<Eigen::Vector3f>& cloth,
                           const Eigen::Isometry3d& camera, const std::string& what, double below_m,
                           double jaw_yaw_rad) {
  std::vector<Eigen::Vector3f> order = cloth;
  std::stable_sort(order.begin(), order.end(), [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return (a - estimate).squaredNorm() < (b - estimate).squaredNorm();
  });
  const std::size_t stride = std::max<std::size_t>(1, order.size() / 16);  // candidates a few cm apart
  for (int attempt = 0; attempt <= params_.max_motion_retries; ++attempt) {
    const std::size_t i = static_cast<std::size_t>(attempt) * stride;
    if (i >= order.size()) break;
    const Eigen::Vector3d target = camera * order[i].cast<double>() - Eigen::Vector3d(0, 0, below_m);
    double yaw = jaw_yaw_rad;
    if (const auto normal = surface_normal_near(cloth, order[i], sheet_patch_m)) {
      const Eigen::Vector3d n = camera.linear() * normal->cast<double>();
      if (n.head<2>().norm() > 0.5) yaw = std::atan2(n.y(), n.x());
    }
    try {
      if (robot_.regrasp(arm, pointing_down(target, yaw))) {
        event("regrasp at " + what + " (candidate " + std::to_string(attempt + 1) + ")");
        return true;
      }
      event("regrasp at " + what + ", candidate " + std::to_string(attempt + 1) + ": nothing between the jaws");
    } catch (const Error& e) {
      ++result_.ik_interruptions;
      event("regrasp at " + what + ", candidate " + std::to_string(attempt + 1) + " skipped (" + e.what() + ")");
    }
  }
  return false;
}

// Seed 002 Fig. 1e–f: stretched between the two grasp points and laid on the table.
bool LoopRun::lay_flat() {
  const double apart = (robot_.arm(0).tool_pose().translation() - robot_.arm(1).tool_pose().translation()).norm();
  const double width = std::clamp(apart, 0.25, params_.max_stretch_width_m);
  bool laid = false;
  learn_table();
  robot_stage("robot_place_flat", [&] {
    for (int attempt = 0; attempt <= params_.max_motion_retries && !laid; ++attempt) {
      try {
        robot_.stretch_and_lay_flat(width, params_.lay_flat_height_m);
        laid = true;
      } catch (const Error& e) {
        ++result_.ik_interruptions;
        event("lay flat interrupted (" + std::string(e.what()) + "), tried again");
        if (!holding_both()) break;
      }
    }
  });
  if (!laid) let_go();
  return laid;
}

// C_g, the laid garment's contour on the folding area, from its colour against the table before it was laid
// (§VI-A's segmentation): cloth lying flat stands too little above the table for its depth to show it.
Contour2 LoopRun::laid_contour(const RgbdFrame& frame) {
  if (!table_background_) return {};
  const Image<std::uint8_t> mask =
      folding::garment_mask(frame, table_background_->colours, table_background_->camera, folding_.outline);
  return mask_contour(mask.view(), to_cloud(frame.depth), robot_.table_camera_pose(), params_.contour_points);
}

// C_g of a fresh capture and Algorithm 2 against `templ`, timed; nothing when no garment is seen.
std::optional<LaidLook> LoopRun::look_at_laid(const Contour2& templ) {
  const RgbdFrame frame = capture();
  LaidLook look;
  StageTimer contour_timer(nullptr, "spreading_table_contour");
  const Contour2 garment = laid_contour(frame);
  look.contour_ms = contour_timer.stop();
  if (garment.empty()) return std::nullopt;
  StageTimer plan_timer(nullptr, "spreading_plan");
  look.plan = plan_spreading(garment, templ, params_.spreading);
  look.plan_ms = plan_timer.stop();
  return look;
}

// The laid garment's largest deformation from its type's template (Algorithm 2's first look, before any
// stroke, which spreading then starts from); nothing when no garment is seen on the folding area. A type
// without a template counts as spread (spreading then fails for want of it).
std::optional<double> LoopRun::laid_deformation() {
  laid_look_.reset();
  const auto templ = knowledge_.spread_templates.find(type_of(result_.garment_class));
  if (templ == knowledge_.spread_templates.end()) {
    const RgbdFrame frame = capture();
    StageTimer seen_timer(&result_.perception_ms["laid_garment"], "laid_garment");
    return laid_contour(frame).empty() ? std::nullopt : std::optional<double>(0.0);
  }
  laid_look_ = look_at_laid(templ->second);
  if (!laid_look_) return std::nullopt;
  return laid_look_->plan.deformation.max_distance_m;
}

// Seed 002 §V: match the laid garment's contour to its type's template and brush out the largest
// deformation (Algorithm 2), then look again, until nothing is deformed beyond d_thresh or after
// max_spreading_steps strokes; the other arm presses the garment down at p_h during each stroke (eq. 10).
StageVerdict LoopRun::spread() {
  const std::string type = type_of(result_.garment_class);
  const auto templ = knowledge_.spread_templates.find(type);
  if (templ == knowledge_.spread_templates.end()) return {"spreading", false, "no spread-out template of a " + type};
  for (int step = 0;; ++step) {
    const std::optional<SpreadingStroke> stroke = spreading_analysis(templ->second, step);
    if (!stroke && result_.deformation_m < 0) return {"spreading", false, "no garment contour seen on the table"};
    if (!stroke) return {"spreading", true, {}};
    const std::string still = "largest deformation " + centimetres(result_.deformation_m) + " cm exceeds d_thresh " +
                              centimetres(params_.spreading.deformation.threshold_m) + " cm";
    if (step == params_.max_spreading_steps)
      return {"spreading", false, still + " after " + std::to_string(step) + " strokes"};
    if ((stroke->end - stroke->start).norm() < params_.min_stroke_m) {
      return {"spreading", false, still + " and the stroke has no length"};
    }
    robot_stage("robot_spreading_step", [&] {
      robot_.spreading_step({stroke->start.x(), stroke->start.y(), 0}, {stroke->end.x(), stroke->end.y(), 0},
                            {stroke->hold.x(), stroke->hold.y(), 0});
      ++result_.spreading_steps;
    });
  }
}

// One look at the table: C_g, Algorithm 2 against the template, each step timed; the stroke to make, or none
// when the garment is spread enough or no contour is seen.
std::optional<SpreadingStroke> LoopRun::spreading_analysis(const Contour2& templ, int step) {
  std::optional<LaidLook> look =
      step == 0 && laid_look_ ? std::exchange(laid_look_, std::nullopt) : look_at_laid(templ);
  result_.deformation_m = -1;
  if (!look) {
    event("spreading: no garment contour on the table");
    return std::nullopt;
  }
  const SpreadingPlan& plan = look->plan;
  result_.perception_ms["spreading_table_contour"].push_back(look->contour_ms);
  result_.perception_ms["spreading_contour"].push_back(look->contour_ms + look->plan_ms);
  for (const auto& [name, ms] : plan.stage_ms) result_.perception_ms["spreading_" + name].push_back(ms);
  result_.deformation_m = plan.deformation.max_distance_m;
  const std::string seen = "spreading analysis " + std::to_string(step + 1) + ": largest deformation " +
                           centimetres(plan.deformation.max_distance_m) + " cm";
  if (!plan.stroke) {
    event(seen + ", within d_thresh " + centimetres(params_.spreading.deformation.threshold_m) + " cm: spread");
    return std::nullopt;
  }
  event(seen + " at " + table_point(plan.deformation.centroid) + ": brush " + table_point(plan.stroke->start) + " → " +
        table_point(plan.stroke->end) + ", hold at " + table_point(plan.stroke->hold));
  return plan.stroke;
}

// Seed 002 §VI: folding pose estimation, the type's folds, each checked by perception (garment_folding.hpp);
// the stage passes when every planned fold was confirmed.
StageVerdict LoopRun::fold(const std::string& garment_type) {
  FoldingHooks hooks;
  hooks.capture = [&] { return capture(); };
  hooks.event = [&](const std::string& what) { event(what); };
  hooks.robot_stage = [&](const std::string& stage, const std::function<void()>& motions) {
    robot_stage(stage, motions);
  };
  hooks.perception_ms = [&](const std::string& stage, double ms) { result_.perception_ms[stage].push_back(ms); };
  // Learned at the lay that got the loop here (a lay is judged only where it was).
  const FoldingOutcome outcome = fold_laid_garment(robot_, garment_type, *table_background_, hooks, folding_);
  result_.folds = outcome.succeeded;
  const std::string confirmed =
      std::to_string(outcome.succeeded) + " of " + std::to_string(outcome.planned) + " folds confirmed by perception";
  event("folding: " + confirmed);
  const bool all = outcome.planned > 0 && outcome.succeeded == outcome.planned;
  return {"folding", all, all ? std::string() : confirmed};
}

RobotLoopResult LoopRun::run() {
  try {
    return stages();
  } catch (const Error& e) {
    if (e.code() != ErrorCode::device_failure) throw;
    judge(stage_, false, std::string("camera: ") + e.what() + " (after every retry)");
    return result_;
  }
}

// Seed 002 §VIII's fail-safe: a garment laid deformed beyond what spreading mends was not unfolded (laid
// between points other than its desired pair); it is picked up from the folding area and unfolded again.
// Laid but still not unfolded after the last restart, it is spread and folded as it lies, and judged.
RobotLoopResult LoopRun::stages() {
  bool again_from_table = false, lost = false, unfolded = false;
  learn_table();  // the folding area is empty now
  for (int restart = 0;; ++restart) {
    stage_ = "pick_up";
    const int attempts_before = result_.pick_attempts;
    const bool picked = again_from_table ? pick_laid_garment() : lost ? pick_dropped_garment() : pick_from_pile();
    if (!picked) {
      if (again_from_table) {  // it still lies there: spread and fold it as it lies
        judge("unfolding", false,
              "laid deformed " + centimetres(result_.deformation_m) +
                  " cm, and the laid garment could not be picked up again");
        break;
      }
      if (lost) {  // picked from the pile once: the garment was lost in unfolding
        judge("unfolding", false, "garment lost in the air, and not picked up again where it fell nor from the pile");
        return result_;
      }
      judge("pick_up", false,
            pick_failure(result_.pick_attempts - attempts_before, 1 + params_.grasp_check.max_retries));
      return result_;
    }
    judge("pick_up", true);
    stage_ = "unfolding";
    std::string why;
    again_from_table = lost = false;
    if (find_and_regrasp() && holding_both() && lay_flat()) {
      const std::optional<double> deformation = laid_deformation();
      if (!deformation) {
        judge("unfolding", false,
              table_background_ ? "no garment seen on the folding area after laying it"
                                : "the table's colours were not learned, so the laid garment cannot be seen");
        return result_;
      }
      result_.deformation_m = *deformation;
      unfolded = *deformation <= params_.unfolded_max_deformation_m;
      if (unfolded) break;
      ++result_.deformed_lays;
      again_from_table = true;
      why = "laid deformed " + centimetres(*deformation) + " cm (more than " +
            centimetres(params_.unfolded_max_deformation_m) + " cm): not unfolded";
    } else {
      ++result_.lost_garment;
      lost = true;
      why = "garment lost or not regrasped";
      let_go();
    }
    if (restart == params_.max_restarts) {
      judge("unfolding", false,
            why + " after " + std::to_string(restart + 1) + " tries (" + std::to_string(params_.max_restarts) +
                " restarts allowed)");
      if (!again_from_table) return result_;
      break;  // laid, if not unfolded: spreading and folding are still tried and judged
    }
    if (again_from_table) {  // the check's look is not spreading's: it counts as the check's own
      result_.perception_ms["laid_garment"].push_back(laid_look_->contour_ms + laid_look_->plan_ms);
      laid_look_.reset();
    }
    event(why + (again_from_table ? ": unfolded again from the folding area" : ": picked up again where it fell"));
  }
  if (unfolded) judge("unfolding", true);
  stage_ = "spreading";
  const StageVerdict spreading = spread();
  judge(spreading.stage, spreading.passed, spreading.reason);
  stage_ = "folding";
  const StageVerdict folding = fold(type_of(result_.garment_class));
  judge(folding.stage, folding.passed, folding.reason);
  return result_;
}

}  // namespace

int folds_for(const std::string& garment_type) {
  return garment_type == "towel" || garment_type == "shorts" || garment_type == "trousers" ? 2 : 3;
}

bool RobotLoopResult::folded() const {
  const auto passed = [&](const std::string& stage) {
    return std::any_of(verdicts.begin(), verdicts.end(),
                       [&](const StageVerdict& v) { return v.stage == stage && v.passed; });
  };
  return passed("pick_up") && passed("folding");
}

double RobotLoopResult::robot_s(const std::string& stage, const SimulatedClock& clock) const {
  double s = 0;
  for (const RobotStageSpan& span : spans) {
    if (span.stage != stage) continue;
    for (std::size_t i = span.first; i < span.end; ++i) s += clock.log()[i].duration_s;
  }
  return s;
}

int RobotLoopResult::actions(const std::string& stage) const {
  return static_cast<int>(std::count_if(spans.begin(), spans.end(),
                                        [&](const RobotStageSpan& s) { return s.stage == stage && s.end > s.first; }));
}

RobotLoopResult run_garment_loop(GarmentRobot& robot, const GarmentKnowledge& knowledge, const RobotLoopParams& params,
                                 const ExecutionContext& ctx) {
  require(robot.arm_count() >= 2, ErrorCode::invalid_argument, "robot loop: needs a dual-arm robot");
  require(knowledge.model != nullptr && knowledge.forest != nullptr &&
              knowledge.class_names.size() == static_cast<std::size_t>(knowledge.model->classes) &&
              knowledge.second_model != nullptr && knowledge.second_forest != nullptr &&
              knowledge.second_class_names.size() == static_cast<std::size_t>(knowledge.second_model->classes),
          ErrorCode::invalid_argument,
          "robot loop: needs both trained forests (lowest point, second point) and a name for each of their classes");
  require(params.pick_arm == 0 || params.pick_arm == 1, ErrorCode::invalid_argument,
          "robot loop: pick_arm must be 0 or 1");
  require(
      params.lift_m > 0 && params.max_frame_retries >= 0 && params.max_motion_retries >= 0 && params.max_restarts >= 0,
      ErrorCode::invalid_argument, "robot loop: lift and retry counts must be positive");
  LoopRun run(robot, knowledge, params, ctx);
  return run.run();
}

}  // namespace weft::engine
