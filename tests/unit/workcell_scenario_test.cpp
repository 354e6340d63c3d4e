// The cloth scenarios of issue 5 part 2 run by the emulated robot: a pile of five, a towel draped over the
// hat-stand, stretched between two grippers and laid flat, pushed by the brush, g-folded — each with the
// physics sanity checks (no NaN, nothing below the table or inside a prop, grasped points in their
// grippers) — and the same seed giving byte-identical files.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "weft/core/error.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/fold_truth.hpp"
#include "weft/hw_emul/scene_files.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {
namespace {

GarmentOptions coarse(float spacing_m = 0.04f) {
  GarmentOptions o;
  o.vertex_spacing_m = spacing_m;
  return o;
}

Garment towel_at(std::uint64_t seed, const Eigen::Vector3f& centre, float spacing_m = 0.04f) {
  Garment towel = make_garment(GarmentType::towel, seed, coarse(spacing_m));
  Eigen::Vector3f middle = Eigen::Vector3f::Zero();
  for (const auto& v : towel.mesh.vertices) middle += v;
  middle /= static_cast<float>(towel.mesh.vertices.size());
  for (auto& v : towel.mesh.vertices) v += centre - middle;
  return towel;
}

void expect_sane(const ClothWorld& world) {
  const float floor = world.parameters().table_height_m + 0.5f * world.parameters().thickness_m - 1e-5f;
  for (const auto& x : world.simulation().positions()) {
    ASSERT_TRUE(x.allFinite());
    EXPECT_GE(x.z(), floor);
    for (const Capsule& c : world.simulation().colliders()) {
      const Eigen::Vector3f axis = c.b - c.a;
      const float s = axis.squaredNorm() > 0 ? std::clamp((x - c.a).dot(axis) / axis.squaredNorm(), 0.0f, 1.0f) : 0.0f;
      EXPECT_GE((x - (c.a + s * axis)).norm(), c.radius_m - 1e-4f);
    }
  }
}

Eigen::Vector3d landmark(Workcell& cell, const std::string& name) {
  return cell.world().simulation().positions()[static_cast<std::size_t>(cell.world().particle(1, name))].cast<double>();
}

TEST(WorkcellScenario, APileOfFiveSettlesOnTheTable) {
  std::vector<Garment> garments;
  const GarmentType types[] = {GarmentType::towel, GarmentType::tshirt, GarmentType::shorts, GarmentType::sweater,
                               GarmentType::towel};
  for (int i = 0; i < 5; ++i) garments.push_back(make_garment(types[i], 20 + i, coarse()));
  const std::vector<Garment> pile = drop_and_crumple(garments, 3);
  ASSERT_EQ(pile.size(), 5u);
  float top = 0;
  for (const Garment& g : pile) {
    for (const auto& v : g.mesh.vertices) {
      ASSERT_TRUE(v.allFinite());
      EXPECT_GE(v.z(), 0.0015f - 1e-5f);
      top = std::max(top, v.z());
    }
  }
  EXPECT_LT(top, 0.4f);  // dropped from up to 0.38 m: it came down
}

TEST(WorkcellScenario, ATowelHangsOverARail) {
  ClothWorld world({towel_at(1, {0.5f, 0.3f, 1.06f})});
  // A towel rail along y, thicker than the towel's 4 cm vertex spacing so no row of particles slips past.
  world.add_prop("rail", {{0.5f, -0.1f, 1.0f}, {0.5f, 0.7f, 1.0f}, 0.03f});
  add_hat_stand(world, {-0.5f, 0.3f, 0}, 1.2f);  // a prop beside it: collides and renders, holds nothing here
  world.settle(600);
  expect_sane(world);
  float highest = 0, lowest = INFINITY;
  for (const auto& x : world.simulation().positions())
    highest = std::max(highest, x.z()), lowest = std::min(lowest, x.z());
  EXPECT_GT(highest, 1.02f);  // resting on the rail, not fallen to the table
  EXPECT_LT(lowest, 0.85f);   // its two halves hang down on either side
  EXPECT_GT(lowest, 0.6f);
}

TEST(WorkcellScenario, StretchedBetweenTwoGrippersAndLaidFlat) {
  // The trials' 2 cm between vertices: coarser meshes' limp hinges keep a crease 3–6 cm high.
  Workcell cell({towel_at(2, {0, 0, 0.002f}, 0.02f)});
  // Both corners of one short side, grasped where the towel lies (no lift: the second grasp needs the cloth
  // where the first left it).
  ASSERT_TRUE(cell.grasp_from_pile(0, landmark(cell, "corner_d"), 0.0, 0.0));
  ASSERT_TRUE(cell.grasp_from_pile(1, landmark(cell, "corner_a"), 0.0, 0.0));
  const double edge = (landmark(cell, "corner_a") - landmark(cell, "corner_d")).norm();
  const double before = cell.clock().now_s();
  cell.stretch_and_lay_flat(0.95 * edge, 0.6);
  EXPECT_NEAR(cell.clock().now_s() - before, cell.durations().place_flat_s, 1e-9);
  expect_sane(cell.world());
  for (const auto& x : cell.world().simulation().positions()) EXPECT_LT(x.z(), 0.03f);
  EXPECT_NEAR((landmark(cell, "corner_a") - landmark(cell, "corner_d")).norm(), 0.95 * edge, 0.06);
  EXPECT_GT((landmark(cell, "corner_b") - landmark(cell, "corner_c")).norm(), 0.4);  // the far edge spread too
  EXPECT_GT((landmark(cell, "corner_b") - landmark(cell, "corner_a")).norm(), 0.3);  // lying at length, not bunched
  // hw_emul's truth of the lay-flat: each gripper let go at the corner it held; a long edge's corners are
  // not the desired pair, a short edge's (fold_truth.hpp).
  ASSERT_EQ(cell.laid_between().size(), 2u);
  EXPECT_EQ(cell.laid_between()[0].landmark, "corner_d");
  EXPECT_EQ(cell.laid_between()[1].landmark, "corner_a");
  for (const LaidGrasp& g : cell.laid_between()) EXPECT_LT(g.distance_m, 0.05) << g.landmark;
  const FoldTruth truth = fold_truth(cell);
  EXPECT_FALSE(truth.laid_at_desired_points);
  EXPECT_NE(truth.laid_reason.find("laid between corner_d"), std::string::npos) << truth.laid_reason;
  // Laid on the folding area, clear of where the pile lies, and in the base camera's view.
  const Eigen::AlignedBox2d area = cell.folding_area();
  const WorkcellCamera& camera = cell.base_camera();
  for (const auto& x : cell.world().simulation().positions()) {
    EXPECT_TRUE(area.contains(x.head<2>().cast<double>())) << x.transpose();
    const Eigen::Vector3f c = camera.pose().inverse() * x;
    const float u = 525 * c.x() / c.z() + 319.5f, v = 525 * c.y() / c.z() + 239.5f;
    EXPECT_TRUE(u >= 0 && u < 640 && v >= 0 && v < 480) << u << ", " << v;
  }
}

// The layout of seed 002 §VII's table: a pile is placed on its own side, outside the folding area, and the
// base camera sees both the pile's centre and every corner of the folding area that lies on the table.
TEST(WorkcellScenario, ThePileLiesBesideTheFoldingAreaAndTheCameraSeesBoth) {
  const WorkcellLayout layout;
  const std::vector<Garment> pile =
      on_pile_area({towel_at(6, {0.1f, -0.2f, 0.002f}), towel_at(7, {0.12f, -0.1f, 0.01f})}, layout);
  Eigen::AlignedBox2f box;
  for (const Garment& g : pile) {
    for (const auto& v : g.mesh.vertices) box.extend(v.head<2>());
  }
  EXPECT_TRUE(box.center().cast<double>().isApprox(layout.pile_centre, 1e-5));
  EXPECT_LT(box.max().x(), layout.folding_area.min().x());  // two towels, 0.62 m across
  Workcell cell(pile, WorkcellOptions{});
  const auto seen = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f c = cell.base_camera().pose().inverse() * p;
    const float u = 525 * c.x() / c.z() + 319.5f, v = 525 * c.y() / c.z() + 239.5f;
    return c.z() > 0 && u >= 0 && u < 640 && v >= 0 && v < 480;
  };
  EXPECT_TRUE(seen({static_cast<float>(layout.pile_centre.x()), static_cast<float>(layout.pile_centre.y()), 0}));
  const Eigen::AlignedBox2d table(Eigen::Vector2d(-0.8, -0.6), Eigen::Vector2d(0.8, 0.6));
  const Eigen::AlignedBox2d on_table = layout.folding_area.intersection(table);
  for (const auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::BottomRight,
                            Eigen::AlignedBox2d::TopLeft, Eigen::AlignedBox2d::TopRight}) {
    const Eigen::Vector2d c = on_table.corner(corner);
    EXPECT_TRUE(seen({static_cast<float>(c.x()), static_cast<float>(c.y()), 0})) << c.transpose();
  }
  EXPECT_THROW(on_pile_area({}, layout), Error);
}

TEST(WorkcellScenario, TheBrushPushesTheClothAlongItsSweep) {
  Workcell cell({towel_at(3, {0, 0, 0.002f})});
  const auto mean_x = [&] {
    double sum = 0;
    for (const auto& x : cell.world().simulation().positions()) sum += x.x();
    return sum / static_cast<double>(cell.world().simulation().positions().size());
  };
  const auto min_x = [&] {  // of the cloth in the brush's path (it is 20 cm long, the towel 40 cm wide)
    float lowest = INFINITY;
    for (const auto& x : cell.world().simulation().positions()) {
      if (std::abs(x.y()) < 0.08f) lowest = std::min(lowest, x.x());
    }
    return lowest;
  };
  const double x0 = mean_x();
  ASSERT_LT(min_x(), -0.28f);
  // A long stroke, past the towel's middle: a short one only compresses the edge, which springs back once
  // the brush lifts (the stretch constraints resist compression as much as stretch).
  cell.spreading_step({-0.45, 0, 0}, {0.1, 0, 0}, {-0.6, 0, 0});  // held off the towel: nothing pressed
  EXPECT_DOUBLE_EQ(cell.clock().now_s(), cell.durations().spreading_step_s);
  expect_sane(cell.world());
  EXPECT_GT(mean_x() - x0, 0.03);
  EXPECT_GT(min_x(), -0.2f);  // the towel's edge went ahead of the brush
}

// Eq. (10)'s holding arm: the cloth pressed under its fingertips stays put while the brush drags the rest;
// held off the towel, the same cloth is dragged along with it.
TEST(WorkcellScenario, TheHoldingArmKeepsTheClothUnderItStill) {
  const Eigen::Vector2d hold(-0.2, 0);
  const auto dragged = [&](const Eigen::Vector3d& press) {
    Workcell cell({towel_at(5, {0, 0, 0.002f}, 0.02f)});  // the trials' mesh: fingertips cover particles
    std::vector<int> near;
    const std::vector<Eigen::Vector3f> before = cell.world().simulation().positions();
    for (int i = 0; i < static_cast<int>(before.size()); ++i) {
      if ((before[static_cast<std::size_t>(i)].head<2>().cast<double>() - hold).norm() < 0.02) near.push_back(i);
    }
    EXPECT_FALSE(near.empty());
    cell.spreading_step({-0.12, 0, 0}, {0.25, 0, 0}, press);
    expect_sane(cell.world());
    double moved = 0;
    for (int i : near) {
      moved = std::max(moved, static_cast<double>((cell.world().simulation().positions()[static_cast<std::size_t>(i)] -
                                                   before[static_cast<std::size_t>(i)])
                                                      .head<2>()
                                                      .norm()));
    }
    return moved;
  };
  const double held = dragged({hold.x(), hold.y(), 0}), free = dragged({-0.8, 0, 0});
  EXPECT_LT(held, 0.005);  // pressed still; after the release it settles by a few millimetres at most
  EXPECT_GT(free, 0.02);   // without the press the stroke drags it along
}

TEST(WorkcellScenario, AGFoldLaysTheFarEdgeOntoTheNearHalf) {
  Workcell cell({towel_at(4, {0, 0, 0.002f})});
  ASSERT_TRUE(cell.grasp_from_pile(0, landmark(cell, "corner_c"), 0.0, 0.0));
  ASSERT_TRUE(cell.grasp_from_pile(1, landmark(cell, "corner_b"), 0.0, 0.0));
  const Eigen::Vector3d c0 = landmark(cell, "corner_c"), b0 = landmark(cell, "corner_b");
  const double before = cell.clock().now_s();
  const double fold_line_y = 0.5 * (c0.y() + landmark(cell, "corner_d").y());
  cell.fold({0, fold_line_y}, {1, 0});
  EXPECT_NEAR(cell.clock().now_s() - before, cell.durations().fold_s, 1e-9);
  expect_sane(cell.world());
  // The grasped corners were carried over the triangle's apex onto their mirror images across the line.
  EXPECT_LT(std::abs(landmark(cell, "corner_c").y() - (2 * fold_line_y - c0.y())), 0.03);
  EXPECT_LT(std::abs(landmark(cell, "corner_b").y() - (2 * fold_line_y - b0.y())), 0.03);
  float min_y = INFINITY, max_y = -INFINITY;
  for (const auto& x : cell.world().simulation().positions())
    min_y = std::min(min_y, x.y()), max_y = std::max(max_y, x.y());
  EXPECT_LT(max_y - min_y, 0.3f);  // half of the 0.4 m towel, and some slack for the fold's bulge
  cell.gripper(0).open();
  cell.gripper(1).open();
  cell.world().settle();
  expect_sane(cell.world());
}

std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void run_and_write(std::uint64_t seed, const std::filesystem::path& directory) {
  WorkcellOptions options;
  options.seed = seed;
  options.faults.noisy_frame = 0.5;
  Workcell cell({towel_at(5, {0, 0, 0.002f})}, options);
  cell.grasp_from_pile(0, landmark(cell, "corner_b"), 0.3, 0.5);
  cell.rotate_for_viewpoint(0, 1.0);
  WorkcellCamera& camera = cell.base_camera();
  const RenderedFrame frame = camera.capture_with_truth();
  std::filesystem::create_directories(directory);
  write_scene_files(cell.world().scene(camera.intrinsics(), camera.pose()), frame, seed, directory.string());
}

TEST(WorkcellScenario, TheSameSeedGivesByteIdenticalFiles) {
  const auto root = std::filesystem::temp_directory_path() / ("weft_workcell_" + std::to_string(::getpid()));
  run_and_write(9, root / "a");
  run_and_write(9, root / "b");
  int compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "a")) {
    EXPECT_EQ(bytes(entry.path()), bytes(root / "b" / entry.path().filename())) << entry.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 6);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace weft::hw_emul
