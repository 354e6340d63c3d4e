// The workcell's composite actions. Arms that move together advance in short joint steps taken in turn, so
// the cloth between two grippers is never stretched by one arm running ahead; the clock is charged once.
#include "weft/hw_emul/workcell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {
constexpr double joint_step_m = 0.05;  // arms moving together take turns every 5 cm
constexpr float brush_radius_m = 0.015f, brush_half_length_m = 0.1f;
// Closed fingertips pressing cloth onto the table hold what lies under them (2 cm fingers, 4 cm long) by
// friction: emulated as the cloth within this radius and this height of the table staying where it is.
constexpr float press_radius_m = 0.02f, press_height_m = 0.012f;
// A garment whose every particle is this high above the table (z = 0) has come up (held, or hanging on one
// held).
constexpr float lifted_clearance_m = 0.05f;

Capsule parked_brush() {  // off the table's near-left corner, out of the cameras' way
  return {{-0.75f, -0.7f, 0.3f}, {-0.75f, -0.5f, 0.3f}, brush_radius_m};
}

Eigen::Isometry3d lerp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(a.linear()).slerp(t, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  pose.translation() = (1 - t) * a.translation() + t * b.translation();
  return pose;
}

}  // namespace

Workcell::Workcell(std::vector<Garment> garments, const WorkcellOptions& options)
    : options_(options), faults_(options.seed, options.faults), world_(std::move(garments), options.cloth) {
  if (options.dual_arm) {
    DualArmRobot robot = make_dual_arm_robot(clock_, &faults_);
    arms_.push_back(std::move(robot.left));
    arms_.push_back(std::move(robot.right));
  } else {
    arms_.push_back(make_single_arm(clock_, &faults_));
  }
  const CameraIntrinsics kinect{525, 525, 319.5, 239.5, 640, 480};
  Eigen::Isometry3f wrist_mount = Eigen::Isometry3f::Identity();  // beside the gripper, looking along its fingers
  wrist_mount.translation() = Eigen::Vector3f(0, 0.06f, -0.12f);
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    grippers_.push_back(
        std::make_unique<JawGripper>(world_, *arms_[i], clock_, &faults_, JawGeometry{}, options.durations));
    range_sensors_.push_back(std::make_unique<EmulatedRangeSensor>(world_, clock_, options.seed + 101 * (i + 1),
                                                                   RangeSensorModel{}, options.durations));
    wrist_cameras_.push_back(std::make_unique<WorkcellCamera>(world_, kinect, *arms_[i], wrist_mount,
                                                              options.seed + 1000003 * (i + 1), &faults_));
  }
  base_camera_ = std::make_unique<WorkcellCamera>(
      world_, kinect, look_at(options.layout.camera_eye, options.layout.camera_target, {0, 1, 0}), options.seed,
      &faults_);
  view_camera_ = std::make_unique<WorkcellCamera>(
      world_, options.layout.view_camera,
      look_at(options.layout.view_camera_eye, options.layout.view_camera_target, {0, 0, 1}), options.seed + 7919,
      &faults_);
  brush_ = world_.add_prop("brush", parked_brush());
  // A dropped pile (drop_and_crumple stops after 6 s of physics) still slumps by centimetres in its first
  // second: let it come to rest before the robot looks at it, or each grasp is planned on a surface that
  // has sunk below the fingertips by the time they close.
  world_.settle(options.rest_frames);
}

std::size_t Workcell::index(int i) const {
  require(i >= 0 && i < arm_count(), ErrorCode::invalid_argument, "workcell: no arm " + std::to_string(i));
  return static_cast<std::size_t>(i);
}
KinematicArm& Workcell::arm(int i) { return *arms_[index(i)]; }
JawGripper& Workcell::gripper(int i) { return *grippers_[index(i)]; }
EmulatedRangeSensor& Workcell::range_sensor(int i) { return *range_sensors_[index(i)]; }
WorkcellCamera& Workcell::wrist_camera(int i) { return *wrist_cameras_[index(i)]; }

Eigen::Isometry3d Workcell::pointing_down(const Eigen::Vector3d& point, double jaw_yaw_rad) {
  return engine::pointing_down(point, jaw_yaw_rad);
}

void Workcell::move_arms(const std::vector<int>& arms, const std::vector<Eigen::Isometry3d>& targets,
                         double duration_s) {
  std::vector<Eigen::Isometry3d> starts;
  double longest = 0;
  for (std::size_t k = 0; k < arms.size(); ++k) {
    starts.push_back(arm(arms[k]).tool_pose());
    longest = std::max(longest, (targets[k].translation() - starts[k].translation()).norm());
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / joint_step_m)));
  for (int s = 1; s <= steps; ++s) {
    for (std::size_t k = 0; k < arms.size(); ++k) {
      const double charge = k == 0 ? duration_s / steps : 0.0;  // the arms move at the same time
      // An injected IK failure is a motion that cannot be planned, drawn once per motion at its first
      // waypoint, not at each 5 cm step (which would make a long motion almost never succeed).
      const Eigen::Isometry3d waypoint = lerp(starts[k], targets[k], static_cast<double>(s) / steps);
      arm(arms[k]).move_through(waypoint, charge, {s == 1, s == steps});
    }
  }
}

bool Workcell::grasp_from_pile(int a, const Eigen::Vector3d& point, double jaw_yaw_rad, double lift_m) {
  require(point.allFinite() && lift_m >= 0, ErrorCode::invalid_argument, "grasp: needs a finite point and a lift ≥ 0");
  JawGripper& jaws = gripper(a);
  require(!jaws.holding(), ErrorCode::invalid_argument, "grasp: the gripper already holds something");
  const double motion_s = options_.durations.grasp_from_pile_s - 2 * options_.durations.gripper_actuation_s;
  // Fingertips 1 cm below the seen surface (never below the table top), so the cloth is between the jaws.
  const double table = std::isnan(options_.cloth.table_height_m) ? -INFINITY : options_.cloth.table_height_m;
  const Eigen::Vector3d tip(point.x(), point.y(), std::max(point.z() - 0.01, table));
  jaws.open();
  move_arms({a}, {pointing_down(tip + Eigen::Vector3d(0, 0, 0.15), jaw_yaw_rad)}, 0.4 * motion_s);
  move_arms({a}, {pointing_down(tip, jaw_yaw_rad)}, 0.2 * motion_s);
  const bool held = close_and_log(a);
  move_arms({a}, {pointing_down(tip + Eigen::Vector3d(0, 0, lift_m), jaw_yaw_rad)}, 0.4 * motion_s);
  return held && jaws.holding();
}

bool Workcell::regrasp(int a, const Eigen::Isometry3d& pose) {
  JawGripper& jaws = gripper(a);
  jaws.open();
  move_arms({a}, {pose}, options_.durations.regrasp_s - 2 * options_.durations.gripper_actuation_s);
  return close_and_log(a);
}

bool Workcell::close_and_log(int a) {
  const bool held = gripper(a).close();
  if (held) grasp_log_.push_back({clock_.now_s(), a, nearest_landmark(a)});
  return held;
}

void Workcell::hold_up(int a, const Eigen::Vector3d& point) {
  require(gripper(a).holding(), ErrorCode::invalid_argument, "hold up: the arm holds nothing");
  require(point.allFinite() && point.z() > 0.05 && point.z() < 1.4, ErrorCode::invalid_argument,
          "hold up: the point must be finite and 0.05–1.4 m above the table");
  Eigen::Isometry3d up = arm(a).tool_pose();
  up.translation() = point;
  move_arms({a}, {up}, options_.durations.free_move_s);
  world_.settle(600);
  lift_log_.push_back({clock_.now_s(), a, garments_lifted(a)});
}

int Workcell::garments_lifted(int a) const {
  std::set<int> lifted;
  for (int g : grippers_[index(a)]->held_objects()) lifted.insert(g);
  for (int g = 1; g <= world_.garment_count(); ++g) {
    if (world_.lowest_z(g) > lifted_clearance_m) lifted.insert(g);
  }
  return static_cast<int>(lifted.size());
}

void Workcell::hand_over(int from, int to, const Eigen::Vector3d& hold_point) {
  require(from != to && gripper(to).holding(), ErrorCode::invalid_argument,
          "hand over: the receiving arm must hold the garment");
  require(hold_point.allFinite() && hold_point.z() > 0.05 && hold_point.z() < 1.4, ErrorCode::invalid_argument,
          "hand over: the hold point must be finite and 0.05–1.4 m above the table");
  gripper(from).open();
  // Up and aside, towards its own end of the table (arm 0 is the left one), out of the receiving arm's way.
  const Eigen::Isometry3d back =
      Eigen::Translation3d((from == 0 ? -0.25 : 0.25), 0, 0) * arm(from).tool_pose() * Eigen::Translation3d(0, 0, -0.1);
  Eigen::Isometry3d up = arm(to).tool_pose();
  up.translation() = hold_point;
  move_arms({from, to}, {back, up}, options_.durations.free_move_s);
  world_.settle(600);
}

void Workcell::rotate_for_viewpoint(int a, double angle_rad) {
  arm(a).rotate_gripper(angle_rad,
                        std::abs(angle_rad) / (2 * std::numbers::pi) * options_.durations.rotation_per_turn_s);
}

void Workcell::stretch_and_lay_flat(double width_m, double height) {
  require(arm_count() == 2 && gripper(0).holding() && gripper(1).holding(), ErrorCode::invalid_argument,
          "lay flat: needs two arms, both holding the garment");
  require(width_m > 0 && width_m < 1.2, ErrorCode::invalid_argument,
          "lay flat: the stretch width must be in (0, 1.2) m");
  const double motion_s = options_.durations.place_flat_s - 2 * options_.durations.gripper_actuation_s;
  require(height > 0.05 && height < 1.2, ErrorCode::invalid_argument,
          "lay flat: the lift height must be in (0.05, 1.2) m");
  const double x = options_.layout.laying_x, start_y = options_.layout.laying_far_y;
  move_arms(
      {0, 1},
      {pointing_down({x - width_m / 2, start_y, height}, 0), pointing_down({x + width_m / 2, start_y, height}, 0)},
      0.3 * motion_s);
  world_.settle(240);
  // The hanging length of the held garment alone: the rest of the pile lies on the table below.
  std::set<int> held;
  for (int a = 0; a < 2; ++a) {
    for (int g : gripper(a).held_objects()) held.insert(g);
  }
  float lowest = INFINITY;
  for (int g : held) lowest = std::min(lowest, world_.lowest_z(g));
  const double hanging = std::max(0.0, height - std::max(0.0f, lowest));
  // Lower the grippers until the hem touches the table, then draw them back by the hanging length while
  // lowering them to the table, as a person lays a shirt down: the cloth lands along +y from the grippers,
  // as long on the table as it hung. Lowering and drawing back at once from the top leaves it that much
  // slack, which lands in a bunch.
  const double low = options_.cloth.thickness_m * 2 + 0.01, touch = std::min(height, low + hanging);
  const double end_y = start_y - hanging;
  move_arms({0, 1},
            {pointing_down({x - width_m / 2, start_y, touch}, 0), pointing_down({x + width_m / 2, start_y, touch}, 0)},
            0.2 * motion_s);
  move_arms({0, 1}, {pointing_down({x - width_m / 2, end_y, low}, 0), pointing_down({x + width_m / 2, end_y, low}, 0)},
            0.5 * motion_s);
  laid_between_ = {nearest_landmark(0), nearest_landmark(1)};
  gripper(0).open();
  gripper(1).open();
  world_.settle();
}

LaidGrasp Workcell::nearest_landmark(int a) {
  LaidGrasp nearest{"", INFINITY};
  const std::vector<int> held = gripper(a).held_objects();
  if (held.empty()) return nearest;
  const Garment g = world_.garments()[static_cast<std::size_t>(held.front() - 1)];
  const Eigen::Vector3f tip = arm(a).tool_pose().translation().cast<float>();
  for (const auto& [name, vertex] : g.landmarks) {
    const Eigen::Vector3f at =
        world_.simulation().positions()[static_cast<std::size_t>(world_.particle(held.front(), name))];
    const double d = (at - tip).norm();
    if (d < nearest.distance_m) nearest = {name, d};
  }
  return nearest;
}

void Workcell::spreading_step(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& hold) {
  const Eigen::Vector3d sweep = to - from;
  require(from.allFinite() && to.allFinite() && sweep.head<2>().norm() > 1e-3, ErrorCode::invalid_argument,
          "spreading step: needs two distinct finite points on the table");
  require(hold.allFinite(), ErrorCode::invalid_argument, "spreading step: the holding point must be finite");
  ClothSimulation& cloth = world_.simulation();
  std::vector<int> pressed;
  for (int i = 0; i < static_cast<int>(cloth.positions().size()); ++i) {
    const Eigen::Vector3f& x = cloth.positions()[static_cast<std::size_t>(i)];
    if (x.z() < press_height_m && (x.head<2>().cast<double>() - hold.head<2>()).norm() < press_radius_m &&
        !cloth.attached(i)) {
      pressed.push_back(i);
      cloth.attach(i, x);
    }
  }
  const Eigen::Vector3f across =
      Eigen::Vector3f(static_cast<float>(-sweep.y()), static_cast<float>(sweep.x()), 0).normalized();
  const auto brush_at = [&](const Eigen::Vector3d& centre) {
    // The bristles reach down to the table, so cloth ahead of the brush is pushed along, not run over.
    const Eigen::Vector3f c(static_cast<float>(centre.x()), static_cast<float>(centre.y()), 0.5f * brush_radius_m);
    return Capsule{c - brush_half_length_m * across, c + brush_half_length_m * across, brush_radius_m};
  };
  clock_.advance(options_.durations.spreading_step_s, "spreading step (brush)");
  const int steps = std::max(1, static_cast<int>(std::ceil(sweep.norm() / 0.005)));  // 5 mm per frame
  for (int s = 0; s <= steps; ++s) {
    world_.move_prop(brush_, brush_at(from + (static_cast<double>(s) / steps) * sweep));
    world_.step(1);
  }
  for (int s = 1; s <= 20; ++s) {  // lift the brush off slowly, so the pushed cloth settles where it is
    Capsule lifted = brush_at(to);
    lifted.a.z() += 0.003f * static_cast<float>(s);
    lifted.b.z() += 0.003f * static_cast<float>(s);
    world_.move_prop(brush_, lifted);
    world_.step(1);
  }
  world_.move_prop(brush_, parked_brush());
  for (int i : pressed) cloth.release(i);
  world_.settle();
}

void Workcell::fold(const Eigen::Vector2d& line_point, const Eigen::Vector2d& line_direction) {
  require(line_point.allFinite() && line_direction.allFinite() && line_direction.norm() > 1e-9,
          ErrorCode::invalid_argument, "fold: needs a finite fold line with a direction");
  std::vector<int> holding;
  std::vector<Eigen::Isometry3d> apex, end;
  const Eigen::Vector2d d = line_direction.normalized();
  for (int a = 0; a < arm_count(); ++a) {
    if (!gripper(a).holding()) continue;
    const Eigen::Isometry3d pose = arm(a).tool_pose();
    const Eigen::Vector2d p = pose.translation().head<2>();
    const Eigen::Vector2d foot = line_point + (p - line_point).dot(d) * d;
    const Eigen::Vector2d mirror = 2 * foot - p;
    const double span = (mirror - p).norm();
    Eigen::Isometry3d top = pose, down = pose;
    top.translation() << foot.x(), foot.y(), pose.translation().z() + 0.5 * span;  // the triangle's apex
    down.translation() << mirror.x(), mirror.y(), pose.translation().z();
    holding.push_back(a);
    apex.push_back(top);
    end.push_back(down);
  }
  require(!holding.empty(), ErrorCode::invalid_argument, "fold: no gripper holds the garment");
  move_arms(holding, apex, 0.5 * options_.durations.fold_s);
  move_arms(holding, end, 0.5 * options_.durations.fold_s);
}

}  // namespace weft::hw_emul
