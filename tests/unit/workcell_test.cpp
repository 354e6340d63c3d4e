// The emulated robot acting on cloth: grasps that take exactly the cloth between the jaws and keep it there,
// the clock charged by the duration table, rotation about the gripper axis, the IR range sensor against the
// table's known height, tactile contact, and every injected fault doing what it says for its seed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {
namespace {

// A coarse towel (0.6 × 0.4 m) lying flat on the table, centred at `centre`, `lift_m` above the top.
Garment towel_on_table(std::uint64_t seed, const Eigen::Vector2f& centre = {0, 0}, float lift_m = 0.002f,
                       float spacing_m = 0.04f, float size_scale = 1.0f) {
  GarmentOptions options;
  options.vertex_spacing_m = spacing_m;
  options.size_scale = size_scale;
  Garment towel = make_garment(GarmentType::towel, seed, options);
  Eigen::Vector3f middle = Eigen::Vector3f::Zero();
  for (const auto& v : towel.mesh.vertices) middle += v;
  middle /= static_cast<float>(towel.mesh.vertices.size());
  for (auto& v : towel.mesh.vertices) v = v - middle + Eigen::Vector3f(centre.x(), centre.y(), lift_m);
  return towel;
}

// The cloth particle nearest to `point`: where a perception stage would say the cloth is. The coarse test
// meshes (4 cm spacing) leave gaps wider than the 2 cm fingers.
Eigen::Vector3d on_cloth(Workcell& cell, const Eigen::Vector3d& point) {
  Eigen::Vector3f best = Eigen::Vector3f::Zero();
  float nearest = INFINITY;
  for (const auto& x : cell.world().simulation().positions()) {
    const float d = (x - point.cast<float>()).norm();
    if (d < nearest) nearest = d, best = x;
  }
  return best.cast<double>();
}

WorkcellOptions with_faults(const FaultRates& rates, std::uint64_t seed = 1) {
  WorkcellOptions o;
  o.seed = seed;
  o.faults = rates;
  return o;
}

// Whether `p` lies between the jaws of a gripper whose tool frame is `tool` (JawGeometry's defaults).
bool between_jaws(const Eigen::Isometry3f& tool, const Eigen::Vector3f& p, float opening = 0.08f) {
  const Eigen::Vector3f q = tool.inverse() * p;
  return std::abs(q.x()) <= opening / 2 + 1e-5f && std::abs(q.y()) <= 0.01f + 1e-5f && q.z() <= 1e-5f &&
         q.z() >= -0.04f - 1e-5f;
}

TEST(Workcell, GraspFromThePileLiftsTheTowelInTwentySeconds) {
  Workcell cell({towel_on_table(1)});
  ASSERT_TRUE(cell.grasp_from_pile(0, on_cloth(cell, {0, 0, 0.002}), 0.0));
  EXPECT_DOUBLE_EQ(cell.clock().now_s(), cell.durations().grasp_from_pile_s);  // seed 002 §VII-B: 20 s
  JawGripper& jaws = cell.gripper(0);
  EXPECT_EQ(jaws.held_objects(), std::vector<int>{1});
  EXPECT_TRUE(jaws.read().contact);
  EXPECT_EQ(jaws.read().contact_points, static_cast<int>(jaws.held_particles().size()));
  // Held cloth stays between the jaws all the way up.
  const Eigen::Isometry3f tool = cell.arm(0).tool_pose().cast<float>();
  ASSERT_FALSE(jaws.held_particles().empty());
  for (int p : jaws.held_particles()) {
    EXPECT_TRUE(between_jaws(tool, cell.world().simulation().positions()[static_cast<std::size_t>(p)]));
  }
  float top = -1;
  for (const auto& x : cell.world().simulation().positions()) {
    ASSERT_TRUE(x.allFinite());
    EXPECT_GE(x.z(), -1e-5f);  // nothing below the table
    top = std::max(top, x.z());
  }
  EXPECT_GT(top, 0.5f);
}

TEST(Workcell, TheJawsTakeExactlyTheClothBetweenThem) {
  Workcell cell({towel_on_table(2)});
  const Eigen::Vector3d point = on_cloth(cell, {0.05, 0.02, 0.0});
  const Eigen::Isometry3d tip = Workcell::pointing_down({point.x(), point.y(), 0.0}, 0.3);
  cell.arm(0).move_to(tip, 5);
  const Eigen::Isometry3f tool = cell.arm(0).tool_pose().cast<float>();
  std::vector<int> expected;
  const auto& x = cell.world().simulation().positions();
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    if (between_jaws(tool, x[static_cast<std::size_t>(i)])) expected.push_back(i);
  }
  ASSERT_FALSE(expected.empty());
  ASSERT_TRUE(cell.gripper(0).close());
  EXPECT_EQ(cell.gripper(0).held_particles(), expected);
  EXPECT_LT(cell.gripper(0).opening_m(), 0.01);
  cell.gripper(0).open();
  EXPECT_FALSE(cell.gripper(0).holding());
  EXPECT_EQ(cell.gripper(0).opening_m(), cell.gripper(0).max_opening_m());
}

// Let go high with nothing else holding it, the towel falls and lies on the table before anyone looks
// again; let go by one arm of two, it goes on hanging from the other.
TEST(Workcell, ClothLetGoInTheAirLandsOnTheTable) {
  Workcell cell({towel_on_table(4)});
  ASSERT_TRUE(cell.grasp_from_pile(0, on_cloth(cell, {-0.2, 0, 0.002}), 0.0, 0.0));
  ASSERT_TRUE(cell.grasp_from_pile(1, on_cloth(cell, {0.2, 0, 0.002}), 0.0, 0.6));
  const auto top = [&] {
    float z = -1;
    for (const auto& x : cell.world().simulation().positions()) z = std::max(z, x.z());
    return z;
  };
  cell.gripper(0).open();
  EXPECT_GT(top(), 0.5f) << "still held by arm 1";
  cell.gripper(1).open();
  EXPECT_LT(top(), 0.2f) << "fallen into a heap on the table (measured 12 cm high)";
}

TEST(Workcell, AHandOverLeavesTheGarmentHangingFromTheOtherArm) {
  Workcell cell({towel_on_table(5)});
  ASSERT_TRUE(cell.grasp_from_pile(0, on_cloth(cell, {-0.2, 0, 0.002}), 0.0, 0.0));
  ASSERT_TRUE(cell.grasp_from_pile(1, on_cloth(cell, {0.2, 0, 0.002}), 0.0, 0.0));
  const Eigen::Vector3d hold(0.3, 0.0, 0.6);
  EXPECT_THROW(cell.hand_over(1, 1, hold), Error);  // an arm cannot hand over to itself
  const double before = cell.clock().now_s();
  cell.hand_over(0, 1, hold);
  EXPECT_FALSE(cell.gripper(0).holding());
  EXPECT_TRUE(cell.gripper(1).holding());
  EXPECT_LT((cell.arm(1).tool_pose().translation() - hold).norm(), 1e-6);
  // Opening the jaws, then one free move of both arms (hw_emul's assumed durations).
  EXPECT_NEAR(cell.clock().now_s() - before, cell.durations().gripper_actuation_s + cell.durations().free_move_s, 1e-9);
  float top = -1;
  for (const auto& x : cell.world().simulation().positions()) top = std::max(top, x.z());
  EXPECT_GT(top, 0.5f);                             // the towel came up with arm 1
  EXPECT_THROW(cell.hand_over(1, 0, hold), Error);  // arm 0 holds nothing to receive it with
}

TEST(Workcell, ClosingOnTheBareTableGraspsNothing) {
  Workcell cell({towel_on_table(3)});
  EXPECT_FALSE(cell.grasp_from_pile(1, {0.6, 0.45, 0.0}, 0.0));
  EXPECT_FALSE(cell.gripper(1).holding());
  EXPECT_FALSE(cell.gripper(1).read().contact);
  EXPECT_THROW(cell.gripper(7), Error);
}

// The direction (mod π) of the largest horizontal spread of the cloth: which way the hanging towel faces.
double facing(const std::vector<Eigen::Vector3f>& x) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : x) mean += p.head<2>().cast<double>();
  mean /= static_cast<double>(x.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : x) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - mean;
    scatter += d * d.transpose();
  }
  return 0.5 * std::atan2(2 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
}

TEST(Workcell, RotationAboutTheGripperAxisTakesItsShareOfATurn) {
  // Fine enough that the jaws pinch several particles: a single one would be a pivot the cloth turns on.
  Workcell cell({towel_on_table(4, {0, 0}, 0.002f, 0.012f, 0.5f)});             // a hand towel, 0.3 × 0.2 m
  ASSERT_TRUE(cell.grasp_from_pile(0, on_cloth(cell, {0.12, 0, 0.002}), 0.0));  // near an edge: a flag, not a fold
  ASSERT_GE(cell.gripper(0).held_particles().size(), 4u);
  cell.world().settle(240);
  const double before = cell.clock().now_s();
  const double facing_before = facing(cell.world().simulation().positions());
  cell.rotate_for_viewpoint(0, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(cell.clock().now_s() - before, cell.durations().rotation_per_turn_s / 4);
  cell.world().settle(240);
  // The hanging towel turned with the gripper by about 90° (its facing is defined modulo 180°).
  const double turned = std::remainder(facing(cell.world().simulation().positions()) - facing_before, std::numbers::pi);
  EXPECT_NEAR(std::abs(turned), std::numbers::pi / 2, 0.35) << turned;
  EXPECT_TRUE(cell.gripper(0).holding());
}

TEST(Workcell, TheRangeSensorSeesTheTowelOnTheTable) {
  Workcell cell({towel_on_table(5)});
  const double start = cell.clock().now_s();
  const engine::RangeScan scan = cell.range_sensor(0).scan({-0.45, 0, 0.2}, {0.45, 0, 0.2}, {0, 0, -1}, 91);
  EXPECT_DOUBLE_EQ(cell.clock().now_s() - start, cell.durations().ir_scan_s);
  ASSERT_EQ(scan.range_m.size(), 91u);
  EXPECT_NEAR(scan.range_m[45], 0.2 - 0.002, 0.005);  // the towel, 2 mm above the table
  EXPECT_NEAR(scan.range_m[0], 0.2, 0.005);           // bare table beyond the towel's edge
  const engine::RangeScan high = cell.range_sensor(0).scan({0, 0, 0.5}, {0.1, 0, 0.5}, {0, 0, -1}, 5);
  for (double r : high.range_m) EXPECT_TRUE(std::isnan(r));  // beyond the 30 cm range
  EXPECT_THROW(cell.range_sensor(0).scan({0, 0, 0.2}, {0, 0, 0.2}, {0, 0, 0}, 5), Error);
  EXPECT_THROW(cell.range_sensor(0).scan({0, 0, 0.2}, {0, 0, 0.2}, {0, 0, -1}, 1), Error);
}

TEST(Workcell, SlipFaultDropsTheGarmentOnTheWayUp) {
  Workcell cell({towel_on_table(6)}, with_faults(FaultRates{0, 0, 1.0, 0, 0}));
  EXPECT_FALSE(cell.grasp_from_pile(0, on_cloth(cell, {0, 0, 0.002}), 0.0));
  EXPECT_FALSE(cell.gripper(0).holding());
  EXPECT_FALSE(cell.gripper(0).read().contact);
  EXPECT_EQ(cell.faults().injected(Fault::grasp_slip), 1);
  cell.world().settle();
  for (const auto& x : cell.world().simulation().positions()) EXPECT_LT(x.z(), 0.2f);  // back on the table
}

TEST(Workcell, EachGarmentsLowestPointIsItsOwn) {
  Workcell cell({towel_on_table(7), towel_on_table(8, {0.03f, 0.02f}, 0.3f)});  // the second 30 cm up
  const auto& x = cell.world().simulation().positions();
  std::vector<float> lowest(3, INFINITY);  // by garment id, from each particle's garment
  for (std::size_t i = 0; i < x.size(); ++i) {
    float& low = lowest[static_cast<std::size_t>(cell.world().garment_of(static_cast<int>(i)))];
    low = std::min(low, x[i].z());
  }
  EXPECT_EQ(cell.world().lowest_z(1), lowest[1]);
  EXPECT_EQ(cell.world().lowest_z(2), lowest[2]);
  EXPECT_THROW(cell.world().lowest_z(3), Error);
}

TEST(Workcell, DoublePickFaultLiftsTwoGarments) {
  const std::vector<Garment> pile{towel_on_table(7), towel_on_table(8, {0.03f, 0.02f}, 0.008f)};
  Workcell clean(pile), faulty(pile, with_faults(FaultRates{0, 0, 0, 0, 1.0}));
  ASSERT_TRUE(clean.grasp_from_pile(0, on_cloth(clean, {0, 0, 0.008}), 0.0));
  ASSERT_TRUE(faulty.grasp_from_pile(0, on_cloth(faulty, {0, 0, 0.008}), 0.0));
  EXPECT_EQ(clean.gripper(0).held_objects().size(), 1u);
  EXPECT_EQ(faulty.gripper(0).held_objects(), (std::vector<int>{1, 2}));
  clean.hold_up(0, clean.viewing_point());
  faulty.hold_up(0, faulty.viewing_point());
  ASSERT_EQ(clean.lift_log().size(), 1u);
  EXPECT_EQ(clean.lift_log()[0].garments, 1);  // the other towel stayed on the table
  ASSERT_EQ(faulty.lift_log().size(), 1u);
  EXPECT_EQ(faulty.lift_log()[0].garments, 2);
}

TEST(Workcell, IkFaultMakesAReachablePoseFail) {
  Workcell cell({towel_on_table(9)}, with_faults(FaultRates{0, 0, 0, 1.0, 0}));
  EXPECT_THROW(cell.grasp_from_pile(0, on_cloth(cell, {0, 0, 0.002}), 0.0), Error);
  EXPECT_GE(cell.faults().injected(Fault::ik_failure), 1);
}

TEST(Workcell, DroppedAndNoisyFramesFollowTheirRates) {
  Workcell dropping({towel_on_table(10)}, with_faults(FaultRates{1.0, 0, 0, 0, 0}));
  try {
    dropping.base_camera().capture();
    FAIL() << "a dropped frame must throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::device_failure);
  }
  Workcell clean({towel_on_table(10)}), noisy({towel_on_table(10)}, with_faults(FaultRates{0, 1.0, 0, 0, 0}));
  const auto error_mm = [](const RenderedFrame& f) {
    double sum = 0;
    int n = 0;
    for (int v = 0; v < f.depth_mm.height(); ++v) {
      for (int u = 0; u < f.depth_mm.width(); ++u) {
        if (f.depth_mm.at(u, v) == 0 || std::isnan(f.true_depth_m.at(u, v))) continue;
        sum += std::abs(f.depth_mm.at(u, v) - 1000.0 * f.true_depth_m.at(u, v));
        ++n;
      }
    }
    return sum / n;
  };
  EXPECT_GT(error_mm(noisy.base_camera().capture_with_truth()),
            2.5 * error_mm(clean.base_camera().capture_with_truth()));
}

TEST(Workcell, TheWristCameraMovesWithItsArm) {
  Workcell cell({towel_on_table(11)});
  const Eigen::Isometry3f before = cell.wrist_camera(0).pose();
  cell.arm(0).move_to(Workcell::pointing_down({0, 0, 0.5}, 0), 5);
  const Eigen::Isometry3f after = cell.wrist_camera(0).pose();
  EXPECT_GT((after.translation() - before.translation()).norm(), 0.05f);
  // Looking down at the towel from 0.5 m: the centre pixel sees cloth about 0.62 m away (mount 12 cm back).
  const RenderedFrame frame = cell.wrist_camera(0).capture_with_truth();
  EXPECT_EQ(frame.labels.at(320, 240, 0), 1);
  EXPECT_NEAR(frame.true_depth_m.at(320, 240), 0.62, 0.02);
}

}  // namespace
}  // namespace weft::hw_emul
