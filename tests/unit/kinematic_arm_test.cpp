// The emulated arms as KDL chains: FK against the WAM's straight-up pose, IK round trips within the limits,
// unreachable poses, limit and size checks, the robot clock, rotation about the gripper axis, IK faults.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "weft/core/error.hpp"
#include "weft/hw_emul/kinematic_arm.hpp"

namespace weft::hw_emul {
namespace {

Eigen::VectorXd random_joints(const engine::Arm& arm, std::mt19937_64& random) {
  const auto limits = arm.joint_limits();
  Eigen::VectorXd q(static_cast<Eigen::Index>(limits.size()));
  for (std::size_t i = 0; i < limits.size(); ++i) {
    // Stay off the limits a little: a pose at a limit is reachable but KDL may land a hair outside it.
    const double margin = 0.05 * (limits[i].upper_rad - limits[i].lower_rad);
    q[static_cast<Eigen::Index>(i)] =
        std::uniform_real_distribution<double>(limits[i].lower_rad + margin, limits[i].upper_rad - margin)(random);
  }
  return q;
}

void expect_within_limits(const engine::Arm& arm, const Eigen::VectorXd& q) {
  const auto limits = arm.joint_limits();
  for (std::size_t i = 0; i < limits.size(); ++i) {
    EXPECT_GE(q[static_cast<Eigen::Index>(i)], limits[i].lower_rad);
    EXPECT_LE(q[static_cast<Eigen::Index>(i)], limits[i].upper_rad);
  }
}

TEST(KinematicArm, WamStandsStraightUpAtZeroJoints) {
  engine::SimulatedClock clock;
  KinematicArm wam(wam_arm(Eigen::Isometry3d::Identity()), clock);
  const Eigen::Isometry3d pose = wam.forward_kinematics(Eigen::VectorXd::Zero(7));
  // Upper arm 0.55 + forearm 0.3 + wrist 0.06 + gripper 0.12; the ±4.5 cm elbow offsets cancel.
  EXPECT_NEAR((pose.translation() - Eigen::Vector3d(0, 0, 1.03)).norm(), 0, 1e-12);
  EXPECT_NEAR((pose.linear() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
}

TEST(KinematicArm, InverseKinematicsRoundTripsWithinTheLimits) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  std::unique_ptr<KinematicArm> wam = make_single_arm(clock);
  std::mt19937_64 random(42);
  for (const KinematicArm* arm : {robot.left.get(), robot.right.get(), wam.get()}) {
    int solved = 0;
    for (int trial = 0; trial < 12; ++trial) {
      const Eigen::Isometry3d pose = arm->forward_kinematics(random_joints(*arm, random));
      const auto q = arm->inverse_kinematics(pose);
      if (!q) continue;  // a limit may exclude every solution the solver finds; most poses must solve
      ++solved;
      expect_within_limits(*arm, *q);
      const Eigen::Isometry3d reached = arm->forward_kinematics(*q);
      EXPECT_LT((reached.translation() - pose.translation()).norm(), 1e-4) << arm->name();
      EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * pose.linear()).angle(), 1e-3) << arm->name();
    }
    EXPECT_GE(solved, 9) << arm->name();
  }
}

TEST(KinematicArm, FarPosesAreNotReachable) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0, 3.0, 0.5);
  EXPECT_FALSE(robot.left->reachable(far));
  EXPECT_THROW(robot.left->move_to(far, 5), Error);
  EXPECT_EQ(clock.now_s(), 0);  // a refused motion takes no robot time
}

TEST(KinematicArm, BothArmsReachDownOntoTheTable) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d(-0.3, 0.3, 0.01), Eigen::Vector3d(0.3, -0.3, 0.9)}) {
    down.translation() = p;
    EXPECT_TRUE(robot.left->reachable(down)) << p.transpose();
    EXPECT_TRUE(robot.right->reachable(down)) << p.transpose();
  }
}

TEST(KinematicArm, MotionAdvancesTheClockAndMovesTheTool) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  target.translation() = Eigen::Vector3d(-0.2, 0.1, 0.3);
  Eigen::Isometry3d followed_to = Eigen::Isometry3d::Identity();
  robot.left->set_follower([&](const Eigen::Isometry3d&, const Eigen::Isometry3d& to, bool) { followed_to = to; });
  robot.left->move_to(target, 7.5);
  EXPECT_DOUBLE_EQ(clock.now_s(), 7.5);
  ASSERT_EQ(clock.log().size(), 1u);
  EXPECT_EQ(clock.log()[0].action, "left: move");
  EXPECT_LT((robot.left->tool_pose().translation() - target.translation()).norm(), 1e-4);
  EXPECT_LT((followed_to.translation() - target.translation()).norm(), 1e-4);
}

// The workcell's 5 cm waypoints are one motion: held cloth catches up once, after the last.
TEST(KinematicArm, TheFollowerHearsWhetherAWaypointEndsItsMotion) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  std::vector<bool> ends;
  robot.left->set_follower(
      [&](const Eigen::Isometry3d&, const Eigen::Isometry3d&, bool motion_ends) { ends.push_back(motion_ends); });
  Eigen::Isometry3d pose = robot.left->tool_pose();
  pose.translation() += Eigen::Vector3d(0, 0.05, 0);
  robot.left->move_through(pose, 1, {.first = true, .last = false});
  pose.translation() += Eigen::Vector3d(0, 0.05, 0);
  robot.left->move_through(pose, 1, {.first = false, .last = true});
  robot.left->move_to(pose, 1);
  robot.left->rotate_gripper(0.1, 1);
  EXPECT_EQ(ends, (std::vector<bool>{false, true, true, true}));
  EXPECT_DOUBLE_EQ(clock.now_s(), 4);
}

TEST(KinematicArm, RotatingTheGripperTurnsAboutItsAxisOnly) {
  engine::SimulatedClock clock;
  DualArmRobot robot = make_dual_arm_robot(clock);
  const Eigen::Isometry3d before = robot.right->tool_pose();
  robot.right->rotate_gripper(std::numbers::pi / 2, 2.25);
  const Eigen::Isometry3d after = robot.right->tool_pose();
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-9);      // the tool point stays put
  EXPECT_LT((after.linear().col(2) - before.linear().col(2)).norm(), 1e-9);  // about the gripper's own axis
  EXPECT_NEAR(after.linear().col(0).dot(before.linear().col(1)), 1, 1e-9);
  EXPECT_THROW(robot.right->rotate_gripper(4 * std::numbers::pi, 1), Error);  // beyond the last joint's ±200°
}

TEST(KinematicArm, BadJointsAreRefused) {
  engine::SimulatedClock clock;
  KinematicArm arm(motoman_arm("m", Eigen::Isometry3d::Identity()), clock);
  EXPECT_THROW(arm.forward_kinematics(Eigen::VectorXd::Zero(5)), Error);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[4] = -std::numbers::pi / 2;  // the B axis stops at −45°
  EXPECT_THROW(arm.forward_kinematics(q), Error);
  ArmModel broken = motoman_arm("b", Eigen::Isometry3d::Identity());
  broken.home[1] = 3.0;
  EXPECT_THROW(KinematicArm(broken, clock), Error);
}

TEST(KinematicArm, InjectedIkFailuresFollowTheSeed) {
  engine::SimulatedClock clock;
  FaultInjector always(1, FaultRates{0, 0, 0, 1.0, 0});
  KinematicArm arm(motoman_arm("m", Eigen::Isometry3d::Identity()), clock, &always);
  EXPECT_FALSE(arm.reachable(arm.tool_pose()));
  EXPECT_EQ(always.injected(Fault::ik_failure), 1);
  const auto pattern = [](std::uint64_t seed) {
    engine::SimulatedClock c;
    FaultInjector half(seed, FaultRates{0, 0, 0, 0.5, 0});
    KinematicArm a(motoman_arm("m", Eigen::Isometry3d::Identity()), c, &half);
    std::vector<bool> reachable;
    for (int i = 0; i < 16; ++i) reachable.push_back(a.reachable(a.tool_pose()));
    return reachable;
  };
  EXPECT_EQ(pattern(7), pattern(7));
  EXPECT_NE(pattern(7), pattern(8));
}

TEST(SimulatedClock, LogsActionsAndRefusesNegativeDurations) {
  engine::SimulatedClock clock;
  clock.advance(20, "grasp");
  clock.advance(0, "nothing");
  EXPECT_DOUBLE_EQ(clock.now_s(), 20);
  EXPECT_DOUBLE_EQ(clock.log()[1].start_s, 20);
  EXPECT_THROW(clock.advance(-1, "back in time"), Error);
  EXPECT_THROW(clock.advance(std::nan(""), "nan"), Error);
}

}  // namespace
}  // namespace weft::hw_emul
