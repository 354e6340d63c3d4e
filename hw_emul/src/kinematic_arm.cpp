// KDL chains for the emulated arms. IK runs KDL's Levenberg–Marquardt solver from deterministic starts (the
// current joints, home, then seeded samples within the limits) and accepts only a solution whose joints,
// after wrapping by whole turns, lie within the limits and whose FK meets the pose to 0.1 mm / 1 mrad.
#include "weft/hw_emul/kinematic_arm.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"

namespace weft::hw_emul {
namespace {
constexpr double deg = std::numbers::pi / 180;
constexpr int ik_attempts = 24;
constexpr double position_tolerance_m = 1e-4, rotation_tolerance_rad = 1e-3;

KDL::Frame to_kdl(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d t = pose.translation();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    KDL::Vector(t.x(), t.y(), t.z()));
}

Eigen::Isometry3d from_kdl(const KDL::Frame& f) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.linear()(i, j) = f.M(i, j);
    pose.translation()[i] = f.p[i];
  }
  return pose;
}

ArmJoint joint(double a, double alpha, double d, double lower_deg, double upper_deg) {
  return ArmJoint{a, alpha, d, 0, {lower_deg * deg, upper_deg * deg}};
}

Eigen::Isometry3d gripper_tool(double length_m) {  // jaw gripper: fingertips `length_m` beyond the flange
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0, 0, length_m);
  return tool;
}

}  // namespace

ArmModel wam_arm(const Eigen::Isometry3d& base) {
  ArmModel m;
  m.name = "wam";
  m.base = base;
  m.joints = {joint(0, -std::numbers::pi / 2, 0, -150, 150),
              joint(0, std::numbers::pi / 2, 0, -113, 113),
              joint(0.045, -std::numbers::pi / 2, 0.55, -157, 157),
              joint(-0.045, std::numbers::pi / 2, 0, -50, 180),
              joint(0, -std::numbers::pi / 2, 0.3, -273, 71),
              joint(0, std::numbers::pi / 2, 0, -90, 90),
              joint(0, 0, 0.06, -172, 172)};
  m.tool = gripper_tool(0.12);
  m.home = (Eigen::VectorXd(7) << 0, 0.6, 0, 1.6, 0, 0.9, 0).finished();
  return m;
}

ArmModel motoman_arm(const std::string& name, const Eigen::Isometry3d& base) {
  ArmModel m;
  m.name = name;
  m.base = base;
  m.joints = {joint(0.15, -std::numbers::pi / 2, 0.45, -170, 170), joint(0.614, 0, 0, -90, 155),
              joint(0.2, -std::numbers::pi / 2, 0, -175, 190),     joint(0, std::numbers::pi / 2, 0.64, -150, 150),
              joint(0, -std::numbers::pi / 2, 0, -45, 180),        joint(0, 0, 0.1, -200, 200)};
  m.joints[1].theta_offset_rad = -std::numbers::pi / 2;  // the lower arm stands upright at zero
  m.tool = gripper_tool(0.15);
  m.home = (Eigen::VectorXd(6) << 0, 0.3, -0.3, 0, 1.2, 0).finished();
  return m;
}

struct KinematicArm::Kdl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;
};

KinematicArm::KinematicArm(ArmModel model, engine::SimulatedClock& clock, FaultInjector* faults)
    : model_(std::move(model)), kdl_(std::make_unique<Kdl>()), clock_(&clock), faults_(faults) {
  require(!model_.joints.empty() && model_.home.size() == static_cast<Eigen::Index>(model_.joints.size()),
          ErrorCode::invalid_argument, "arm '" + model_.name + "': needs joints and a home of the same size");
  for (const ArmJoint& j : model_.joints) {
    require(j.limits.lower_rad < j.limits.upper_rad, ErrorCode::invalid_argument,
            "arm '" + model_.name + "': a joint's lower limit is not below its upper limit");
    kdl_->chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j.a_m, j.alpha_rad, j.d_m, j.theta_offset_rad)));
  }
  kdl_->chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(model_.tool)));
  kdl_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(kdl_->chain);
  kdl_->ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(kdl_->chain, 1e-8, 400);
  require(within_limits(model_.home), ErrorCode::invalid_argument,
          "arm '" + model_.name + "': home is outside the limits");
  joints_ = model_.home;
}

KinematicArm::~KinematicArm() = default;

std::vector<engine::JointLimits> KinematicArm::joint_limits() const {
  std::vector<engine::JointLimits> limits;
  for (const ArmJoint& j : model_.joints) limits.push_back(j.limits);
  return limits;
}

bool KinematicArm::within_limits(const Eigen::VectorXd& q) const {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const auto& l = model_.joints[static_cast<std::size_t>(i)].limits;
    if (!(q[i] >= l.lower_rad && q[i] <= l.upper_rad)) return false;
  }
  return true;
}

Eigen::Isometry3d KinematicArm::forward_kinematics(const Eigen::VectorXd& q) const {
  require(q.size() == static_cast<Eigen::Index>(model_.joints.size()), ErrorCode::size_mismatch,
          "arm '" + model_.name + "': FK needs " + std::to_string(model_.joints.size()) + " joints");
  require(within_limits(q), ErrorCode::invalid_argument, "arm '" + model_.name + "': joints outside their limits");
  KDL::JntArray in(static_cast<unsigned>(q.size()));
  in.data = q;
  KDL::Frame out;
  kdl_->fk->JntToCart(in, out);
  return model_.base * from_kdl(out);
}

std::optional<Eigen::VectorXd> KinematicArm::inverse_kinematics(const Eigen::Isometry3d& pose) const {
  require(pose.matrix().allFinite(), ErrorCode::invalid_argument, "arm '" + model_.name + "': IK target is not finite");
  if (faults_ != nullptr && faults_->occurs(Fault::ik_failure)) return std::nullopt;
  return solve_ik(pose);
}

std::optional<Eigen::VectorXd> KinematicArm::solve_ik(const Eigen::Isometry3d& pose) const {
  require(pose.matrix().allFinite(), ErrorCode::invalid_argument, "arm '" + model_.name + "': IK target is not finite");
  const KDL::Frame target = to_kdl(model_.base.inverse() * pose);
  const auto n = static_cast<unsigned>(model_.joints.size());
  std::mt19937_64 random(0x1c0ffee);  // the same starts for every query: the same pose gives the same joints
  for (int attempt = 0; attempt < ik_attempts; ++attempt) {
    KDL::JntArray start(n), solution(n);
    if (attempt == 0)
      start.data = joints_;
    else if (attempt == 1)
      start.data = model_.home;
    else {
      for (unsigned i = 0; i < n; ++i) {
        const auto& l = model_.joints[i].limits;
        start(i) = std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(random);
      }
    }
    kdl_->ik->CartToJnt(start, target, solution);
    Eigen::VectorXd q = solution.data;
    for (Eigen::Index i = 0; i < q.size(); ++i) {  // a revolute joint may reach the same angle a turn away
      const auto& l = model_.joints[static_cast<std::size_t>(i)].limits;
      while (q[i] > l.upper_rad) q[i] -= 2 * std::numbers::pi;
      while (q[i] < l.lower_rad) q[i] += 2 * std::numbers::pi;
    }
    if (!within_limits(q)) continue;
    const Eigen::Isometry3d reached = forward_kinematics(q);
    const double position_error = (reached.translation() - pose.translation()).norm();
    const double rotation_error = Eigen::AngleAxisd(reached.linear().transpose() * pose.linear()).angle();
    if (position_error < position_tolerance_m && rotation_error < rotation_tolerance_rad) return q;
  }
  return std::nullopt;
}

void KinematicArm::go(const Eigen::VectorXd& q, double duration_s, const std::string& action, bool motion_ends) {
  const Eigen::Isometry3d from = tool_pose();
  clock_->advance(duration_s, model_.name + ": " + action);
  joints_ = q;
  if (follower_) follower_(from, tool_pose(), motion_ends);
}

void KinematicArm::move_to(const Eigen::Isometry3d& pose, double duration_s) {
  move_through(pose, duration_s, {.first = true, .last = true});
}

void KinematicArm::move_through(const Eigen::Isometry3d& pose, double duration_s, Waypoint waypoint) {
  const std::optional<Eigen::VectorXd> q = waypoint.first ? inverse_kinematics(pose) : solve_ik(pose);
  require(q.has_value(), ErrorCode::invalid_argument, "arm '" + model_.name + "': the pose is not reachable");
  go(*q, duration_s, "move", waypoint.last);
}

void KinematicArm::rotate_gripper(double angle_rad, double duration_s) {
  Eigen::VectorXd q = joints_;
  q[q.size() - 1] += angle_rad;
  require(within_limits(q), ErrorCode::invalid_argument,
          "arm '" + model_.name + "': rotating the gripper by that much leaves the last joint's limits");
  go(q, duration_s, "rotate gripper");
}

DualArmRobot make_dual_arm_robot(engine::SimulatedClock& clock, FaultInjector* faults) {
  // Bases level with the table top, 0.2 m behind its near edge (y = −0.6), facing +y across it.
  const auto base = [](double x) {
    Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
    b.translation() = Eigen::Vector3d(x, -0.8, 0.0);
    b.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
    return b;
  };
  DualArmRobot robot;
  robot.left = std::make_unique<KinematicArm>(motoman_arm("left", base(-0.45)), clock, faults);
  robot.right = std::make_unique<KinematicArm>(motoman_arm("right", base(0.45)), clock, faults);
  return robot;
}

std::unique_ptr<KinematicArm> make_single_arm(engine::SimulatedClock& clock, FaultInjector* faults) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, -0.8, -0.1);
  base.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  return std::make_unique<KinematicArm>(wam_arm(base), clock, faults);
}

}  // namespace weft::hw_emul
