// The coat-check regrasp of seed 004 §V-B (coat_check.hpp): one object per run keeps the robot, the
// parameters and the log; each stage is a short member function.
#include "weft/engine/tasks/coat_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/core/stage_timer.hpp"
#include "weft/engine/boundary/polygon_distance.hpp"
#include "weft/engine/tasks/frame_capture.hpp"

namespace weft::engine {
namespace {

std::string centimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f cm", m * 100);
  return text;
}

// The tool pose of a boundary grasp for jaws: the fingers along the approach, the jaws closing across the
// segment (approach × orientation), the fingertips `reach_m` past the segment's middle. The jaws' middle
// lies `outside_m` out of the opening (away from `centre`, the boundary's middle), so that the inner jaw,
// the paper's thumb, reaches just inside the rim and the jaws do not span the opening's far side.
Eigen::Isometry3d jaw_pose(const boundary::BoundaryGrasp& g, const Eigen::Vector3d& centre, double reach_m,
                           double outside_m) {
  const Eigen::Vector3d z = g.approach.normalized();
  const Eigen::Vector3d held = 0.5 * (g.segment.points.front() + g.segment.points.back());
  Eigen::Vector3d x = z.cross(g.orientation).normalized();
  if (x.dot(held - centre) < 0) x = -x;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = held + reach_m * z + outside_m * x;
  return pose;
}

// One look: the detection on the averaged frames and its polygon in the world frame.
struct Look {
  boundary::Detection detection;
  std::vector<Eigen::Vector3d> polygon_world;
};

class CoatCheckRun {
 public:
  CoatCheckRun(GarmentRobot& robot, const CoatCheckParams& params, const ExecutionContext& ctx)
      : robot_(robot), params_(params), ctx_(ctx) {}
  CoatCheckResult run();

 private:
  void event(const std::string& what) { result_.events.push_back({robot_.clock().now_s(), what}); }
  bool judge(const std::string& stage, bool passed, const std::string& reason = {});
  RgbdFrame capture(RgbdCamera& camera);
  bool pick();
  std::optional<boundary::PickupGrasp> pickup_target();
  bool observe();
  bool find_opening();
  Look look();
  bool regrasp();
  std::optional<Eigen::Vector3d> reach_boundary();
  bool rim_seen_held(const Eigen::Vector3d& rim_point);

  GarmentRobot& robot_;
  CoatCheckParams params_;
  ExecutionContext ctx_;
  CoatCheckResult result_;
  std::vector<Eigen::Vector3d> last_polygon_camera_;  // the last look that found the boundary
  std::optional<boundary::Segment> segment_before_;   // the segment chosen in the look before it
};

bool CoatCheckRun::judge(const std::string& stage, bool passed, const std::string& reason) {
  if (!passed) event("stage " + stage + " failed: " + reason);
  result_.verdicts.push_back({stage, passed, passed ? std::string() : reason});
  return passed;
}

RgbdFrame CoatCheckRun::capture(RgbdCamera& camera) {
  return capture_with_retries(camera, params_.max_frame_retries,
                              [&](const std::string& why) { event("dropped frame (" + why + "): captured again"); });
}

// Eq. (6) on the table camera's cloud in the world frame; nothing when no cap is seen.
std::optional<boundary::PickupGrasp> CoatCheckRun::pickup_target() {
  const RgbdFrame frame = capture(robot_.table_camera());
  StageTimer timer(&result_.perception_ms["cap_pickup_grasp"], "cap_pickup_grasp");
  const OrganizedCloud cloud = to_cloud(frame.depth);
  const Eigen::Isometry3d camera = robot_.table_camera_pose();
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < cloud.height(); ++v)
    for (int u = 0; u < cloud.width(); ++u)
      if (std::isfinite(cloud.z.at(u, v)))
        points.push_back(camera * Eigen::Vector3d(cloud.x.at(u, v), cloud.y.at(u, v), cloud.z.at(u, v)));
  try {
    return boundary::pickup_grasp(points, params_.pickup);
  } catch (const Error& e) {
    event(std::string("pick-up grasp: ") + e.what());
    return std::nullopt;
  }
}

// §V-B.2: the grasp of eq. (6) straight down, the jaws closing along v_2 (the thumb–forefinger hole along
// −v_1), lifted and held up before the view camera; the gripper's sensor says whether the cap came along.
bool CoatCheckRun::pick() {
  const std::optional<boundary::PickupGrasp> target = pickup_target();
  if (!target) return judge("picked", false, "no cap seen on the table");
  result_.pick_arm = pickup_hand(*target);
  const double jaw_yaw = std::atan2(target->v1.x(), -target->v1.y());  // v_2 = v_1 turned a quarter
  event("pick-up grasp at " + centimetres(target->position.z()) + " height by arm " + std::to_string(result_.pick_arm));
  // A motion that failed (an IK failure) is tried again from the start: the failure may be the solver's.
  for (int motion = 0;; ++motion) {
    try {
      if (!robot_.grasp_from_pile(result_.pick_arm, target->position, jaw_yaw, params_.lift_m))
        return judge("picked", false, "nothing between the jaws after the pick-up grasp");
      robot_.hold_up(result_.pick_arm, robot_.viewing_point());
      break;
    } catch (const Error& e) {
      if (robot_.gripper(result_.pick_arm).holding()) robot_.gripper(result_.pick_arm).open();
      const std::string failed = std::string("pick-up motion failed (") + e.what() + ")";
      if (motion == params_.max_motion_retries) return judge("picked", false, failed);
      event(failed + ", tried again");
    }
  }
  const bool held = robot_.gripper(result_.pick_arm).holding();
  return judge("picked", held, "the cap slipped out while it was held up");
}

// k frames of the view camera, averaged by the detector, in a region around the holding gripper (§IV-C).
Look CoatCheckRun::look() {
  RgbdCamera& camera = robot_.view_camera();
  const CameraIntrinsics intrinsics = camera.intrinsics();
  Image<float> frames(intrinsics.width, intrinsics.height, params_.frames_per_look);
  for (int k = 0; k < params_.frames_per_look; ++k) {
    const RgbdFrame f = capture(camera);
    for (int y = 0; y < intrinsics.height; ++y)
      for (int x = 0; x < intrinsics.width; ++x) {
        const std::uint16_t raw = f.depth.depth.at(x, y);
        frames.at(x, y, k) = raw == 0 ? NAN : static_cast<float>(raw * f.depth.depth_scale_m);
      }
  }
  robot_.clock().advance(params_.frames_per_look / params_.camera_hz, "view camera: depth frames");
  StageTimer timer(&result_.perception_ms["boundary_detection"], "boundary_detection");
  const Eigen::Isometry3d to_world = robot_.view_camera_pose();
  const Eigen::Vector3d gripper = to_world.inverse() * robot_.arm(result_.pick_arm).tool_pose().translation();
  const boundary::Roi roi = boundary::roi_around(gripper, params_.roi_radius_m, intrinsics);
  Look l{boundary::detect(frames.view(), intrinsics, roi, params_.detection, ctx_), {}};
  for (const Eigen::Vector3d& p : l.detection.polygon_3d) l.polygon_world.push_back(to_world * p);
  return l;
}

// §V-B.2: the held cap turned to each viewpoint in turn until a look finds its opening; false when none
// does (as the paper's one detection failure: the cap turned so the opening was not visible to the sensor).
bool CoatCheckRun::find_opening() {
  double at = 0;
  for (double angle : params_.viewpoints_deg) {
    const double turn = (angle - at) * std::numbers::pi / 180;
    try {
      if (turn != 0) {
        robot_.rotate_for_viewpoint(result_.pick_arm, turn);
        robot_.hold_up(result_.pick_arm, robot_.viewing_point());  // let it hang still: a swinging cap blurs k frames
      }
      at = angle;
    } catch (const Error& e) {
      event("viewpoint " + std::to_string(static_cast<int>(angle)) + "° skipped (" + e.what() + ")");
      continue;
    }
    const Look l = look();
    if (l.detection.chosen) {
      result_.viewpoint_deg = angle;
      event("viewpoint " + std::to_string(static_cast<int>(angle)) + "°: the opening is seen");
      return true;
    }
    event("viewpoint " + std::to_string(static_cast<int>(angle)) + "°: no boundary (" + l.detection.failure + ")");
  }
  return false;
}

// §IV-D: at the viewpoint that shows the opening, the segment of least E over consecutive looks, E_dist
// (eq. 3) against the look before.
bool CoatCheckRun::observe() {
  if (!find_opening()) return judge("boundary_perceived", false, "no viewpoint shows the opening");
  const Eigen::Isometry3d to_world = robot_.view_camera_pose();
  std::optional<boundary::Segment> previous;
  bool last_found = false;
  for (int i = 0; i < params_.looks; ++i) {
    const Look l = look();
    StageTimer timer(&result_.perception_ms["boundary_grasp"], "boundary_grasp");
    const std::optional<boundary::BoundaryGrasp> g =
        l.detection.chosen ? boundary::boundary_grasp_seen(l.detection.polygon_3d, to_world, previous, params_.grasp)
                           : std::nullopt;
    last_found = g.has_value();
    if (!g) {
      event("look " + std::to_string(i + 1) + ": no boundary (" +
            (l.detection.failure.empty() ? "polygon too short" : l.detection.failure) + ")");
      continue;
    }
    ++result_.detections;
    segment_before_ = previous;
    previous = g->segment;
    last_polygon_camera_ = l.detection.polygon_3d;
    result_.boundary_world = l.polygon_world;
    event("look " + std::to_string(i + 1) + ": boundary of " + std::to_string(l.polygon_world.size()) +
          " corners, E = " + std::to_string(g->segment.energy));
  }
  const bool perceived = last_found && result_.detections >= params_.min_detections;
  return judge("boundary_perceived", perceived,
               "the boundary was found in " + std::to_string(result_.detections) + " of " +
                   std::to_string(params_.looks) + " looks" + (last_found ? "" : ", not in the last"));
}

// The boundary grasp of the last look at the steepest approach the free arm reaches; the jaws' rim point.
std::optional<Eigen::Vector3d> CoatCheckRun::reach_boundary() {
  const Eigen::Isometry3d to_world = robot_.view_camera_pose();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : last_polygon_camera_) centre += to_world * p;
  centre /= static_cast<double>(last_polygon_camera_.size());
  for (double elevation : params_.approach_elevations_deg) {
    boundary::GraspParams p = params_.grasp;
    p.max_elevation_deg = elevation;
    const std::optional<boundary::BoundaryGrasp> g =
        boundary::boundary_grasp_seen(last_polygon_camera_, to_world, segment_before_, p);
    if (!g) return std::nullopt;
    const double outside = 0.5 * robot_.gripper(result_.regrasp_arm).max_opening_m() - params_.thumb_inside_m;
    const Eigen::Isometry3d pose = jaw_pose(*g, centre, params_.rim_reach_m, std::max(0.0, outside));
    if (!robot_.arm(result_.regrasp_arm).reachable(pose)) continue;
    result_.grasp = g;
    try {
      const bool closed = robot_.regrasp(result_.regrasp_arm, pose);
      event("boundary grasp at " + std::to_string(static_cast<int>(elevation)) +
            "° elevation: " + (closed ? "jaws closed on cloth" : "nothing between the jaws"));
      if (!closed) return std::nullopt;
      return 0.5 * (g->segment.points.front() + g->segment.points.back());
    } catch (const Error& e) {
      event(std::string("boundary grasp motion failed (") + e.what() + ")");
    }
  }
  event("boundary grasp: no approach the free arm reaches");
  return std::nullopt;
}

// The engine's check from its sensors: the jaws hold cloth, and the opening, looked at again (up to `looks`
// times, as the detection flickers between frames), runs between them: the held rim point lies within
// held_rim_m of the first boundary seen.
bool CoatCheckRun::rim_seen_held(const Eigen::Vector3d& rim_point) {
  if (!robot_.gripper(result_.regrasp_arm).holding()) return false;
  for (int i = 0; i < params_.looks; ++i) {
    const Look l = look();
    if (l.polygon_world.empty()) continue;
    StageTimer timer(&result_.perception_ms["rim_check"], "rim_check");
    const double off = boundary::distance_to_polygon(l.polygon_world, rim_point);
    event("rim check: the boundary seen again passes " + centimetres(off) + " from the jaws");
    return off <= params_.held_rim_m;
  }
  event("rim check: the boundary is not seen again in " + std::to_string(params_.looks) + " looks");
  return false;
}

bool CoatCheckRun::regrasp() {
  result_.regrasp_arm = result_.pick_arm == 0 ? 1 : 0;
  const std::optional<Eigen::Vector3d> rim_point = reach_boundary();
  if (!rim_point) return judge("boundary_regrasp", false, "the free hand did not close on the boundary");
  return judge("boundary_regrasp", rim_seen_held(*rim_point), "the rim is not seen between the jaws");
}

CoatCheckResult CoatCheckRun::run() {
  try {
    if (!pick()) return result_;
    params_.grasp.left_hand = result_.pick_arm == 1;  // eq. (4)'s v_des is the free hand's
    if (!observe()) return result_;
    regrasp();
  } catch (const Error& e) {
    if (e.code() != ErrorCode::device_failure) throw;
    const char* stage = result_.verdicts.empty()       ? "picked"
                        : result_.verdicts.size() == 1 ? "boundary_perceived"
                                                       : "boundary_regrasp";
    judge(stage, false, std::string("camera: ") + e.what() + " (after every retry)");
  }
  return result_;
}

}  // namespace

bool CoatCheckResult::rim_held() const {
  return verdicts.size() == 3 && std::all_of(verdicts.begin(), verdicts.end(), [](const auto& v) { return v.passed; });
}

int pickup_hand(const boundary::PickupGrasp& grasp) { return grasp.orientation.x() < 0 ? 0 : 1; }

CoatCheckResult run_coat_check(GarmentRobot& robot, const CoatCheckParams& params, const ExecutionContext& ctx) {
  require(robot.arm_count() >= 2, ErrorCode::invalid_argument, "coat check: needs a dual-arm robot");
  require(params.lift_m > 0 && params.frames_per_look >= 1 && params.looks >= 1 && params.min_detections >= 1 &&
              params.min_detections <= params.looks && params.camera_hz > 0 && params.roi_radius_m > 0 &&
              params.rim_reach_m >= 0 && params.thumb_inside_m >= 0 && params.held_rim_m > 0 &&
              params.max_frame_retries >= 0 && params.max_motion_retries >= 0 &&
              !params.approach_elevations_deg.empty() && !params.viewpoints_deg.empty(),
          ErrorCode::invalid_argument,
          "coat check: lift, frames, looks (≥ min_detections ≥ 1), camera rate, region, reach and check distance "
          "must be positive, and some viewpoint and approach elevation given");
  CoatCheckRun run(robot, params, ctx);
  return run.run();
}

}  // namespace weft::engine
