// Cloth physics sanity: hanging cloth stays on its gripper and barely stretches, dropped cloth rests on the
// table without passing through it and keeps its flat pattern as its rest shape, cloth at rest sleeps until
// something comes near, nothing becomes NaN, and the same seed gives the same cloth.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "weft/core/error.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/cloth_world.hpp"
#include "weft/hw_emul/scene.hpp"

namespace weft::hw_emul {
namespace {

GarmentOptions coarse() {
  GarmentOptions o;
  o.vertex_spacing_m = 0.04f;  // keeps the tests quick; the physics is the same
  return o;
}

double max_edge_stretch(const TriangleMesh& rest, const TriangleMesh& now) {
  double worst = 0;
  for (const auto& t : rest.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double r = (rest.vertices[a] - rest.vertices[b]).norm();
      if (r > 1e-6) worst = std::max(worst, (now.vertices[a] - now.vertices[b]).norm() / r);
    }
  }
  return worst;
}

TEST(Cloth, TowelHungByACornerStaysOnTheGripperAndBarelyStretches) {
  const Garment towel = make_garment(GarmentType::towel, 1, coarse());
  const Eigen::Vector3f gripper(0.1f, 0.2f, 1.2f);
  const Garment hanging = hang(towel, {"corner_b"}, {gripper});
  const auto& v = hanging.mesh.vertices;
  EXPECT_EQ(v[towel.landmarks.at("corner_b")], gripper);
  for (const auto& p : v) {
    ASSERT_TRUE(p.allFinite());
    EXPECT_LE(p.z(), gripper.z() + 1e-4f);
  }
  // One particle carries the towel, so its few edges take the whole weight; Bullet's soft body stretched 7x here.
  EXPECT_LT(max_edge_stretch(towel.mesh, hanging.mesh), 1.10);
  // The far corner hangs well below the gripper: the towel's diagonal is 0.72 m.
  EXPECT_LT(v[towel.landmarks.at("corner_d")].z(), gripper.z() - 0.4f);
}

TEST(Cloth, TwoGrippersHoldTheirPointsApart) {
  const Garment shirt = make_garment(GarmentType::tshirt, 2, coarse());
  const Garment hanging = hang(shirt, {"left_shoulder", "right_shoulder"}, {{-0.2f, 0, 1.3f}, {0.2f, 0, 1.3f}});
  EXPECT_EQ(hanging.mesh.vertices[shirt.landmarks.at("left_shoulder")], Eigen::Vector3f(-0.2f, 0, 1.3f));
  EXPECT_EQ(hanging.mesh.vertices[shirt.landmarks.at("right_shoulder")], Eigen::Vector3f(0.2f, 0, 1.3f));
  EXPECT_LT(hanging.mesh.vertices[shirt.landmarks.at("left_bottom_corner")].z(), 1.0f);
}

TEST(Cloth, DroppedGarmentsRestOnTheTableNotBelowIt) {
  std::vector<Garment> garments{make_garment(GarmentType::towel, 3, coarse()),
                                make_garment(GarmentType::shorts, 4, coarse())};
  const std::vector<Garment> pile = drop_and_crumple(garments, 5);
  const ClothParameters p;
  float top = 0;
  for (const Garment& g : pile) {
    for (const auto& v : g.mesh.vertices) {
      ASSERT_TRUE(v.allFinite());
      EXPECT_GE(v.z(), p.table_height_m + 0.5f * p.thickness_m - 1e-5f);
      top = std::max(top, v.z());
    }
    EXPECT_LT(max_edge_stretch(garments[0].mesh, pile[0].mesh), 1.1);
  }
  EXPECT_LT(top, 0.15f);  // settled, not floating where it was dropped from
}

// How far a garment hanging from `landmark` reaches below it.
float hanging_length(const Garment& hanging, const std::string& landmark) {
  float lowest = INFINITY;
  for (const auto& v : hanging.mesh.vertices) lowest = std::min(lowest, v.z());
  return hanging.mesh.vertices[hanging.landmarks.at(landmark)].z() - lowest;
}

TEST(Cloth, ACrumpledGarmentKeepsItsPatternAsRestShapeAndHangsNearlyAsLongAsAFlatOne) {
  const Garment shirt = make_garment(GarmentType::tshirt, 8, coarse());
  const Garment crumpled = drop_and_crumple({shirt}, 9).front();
  ASSERT_EQ(crumpled.rest_vertices, shirt.mesh.vertices);  // the pattern, not the crumple, is its rest shape
  ClothParameters air;
  air.table_height_m = NAN;
  ClothWorld world({crumpled}, air);
  const int sleeve = world.particle(1, "right_sleeve_end");
  world.simulation().attach(sleeve, world.simulation().positions()[static_cast<std::size_t>(sleeve)]);
  world.settle(900);
  const Garment lifted = world.garments().front();
  EXPECT_EQ(lifted.rest_vertices, shirt.mesh.vertices);
  const float flat = hanging_length(hang(shirt, {"right_sleeve_end"}, {{0, 0, 1.5f}}, air), "right_sleeve_end");
  // Measured 0.78 m against 0.83 m flat: its layers' contacts keep a tuck. (The rest shape is checked above:
  // with the crumple as its rest shape, the bug this guards, it also hangs within 5 % of flat.)
  EXPECT_NEAR(hanging_length(lifted, "right_sleeve_end"), flat, 0.1f * flat);
}

TEST(Cloth, SameSeedSameCloth) {
  const std::vector<Garment> g{make_garment(GarmentType::towel, 6, coarse())};
  const auto a = drop_and_crumple(g, 9), b = drop_and_crumple(g, 9);
  EXPECT_EQ(a[0].mesh.vertices, b[0].mesh.vertices);
}

TEST(Cloth, LandmarksFollowTheMeshIntoTheScene) {
  const Garment towel = make_garment(GarmentType::towel, 1, coarse());
  const Garment hanging = hang(towel, {"corner_a"}, {{0, 0, 1}});
  Scene scene;
  add_garment(scene, hanging, Eigen::Isometry3f::Identity());
  EXPECT_EQ(scene.landmarks.at("garment1/corner_c"), hanging.mesh.vertices[towel.landmarks.at("corner_c")]);
}

// A towel lies still while shorts 1 m away are lifted by their waist, and the shorts are then carried over it.
TEST(Cloth, ClothAtRestSleepsUntilMovingClothOrAColliderComesNear) {
  ClothWorld world({laid_flat(make_garment(GarmentType::towel, 3, coarse()), {-0.5f, 0}),
                    laid_flat(make_garment(GarmentType::shorts, 4, coarse()), {0.5f, 0})},
                   ClothParameters{});
  ClothSimulation& sim = world.simulation();
  const int towel = world.particle(1, "corner_a"), waist = world.particle(2, "left_waist");
  const Eigen::Vector3f start = sim.positions()[static_cast<std::size_t>(waist)];
  const auto lift_to = [&](const Eigen::Vector3f& to, int frames) {
    const Eigen::Vector3f from = sim.positions()[static_cast<std::size_t>(waist)];
    for (int f = 1; f <= frames; ++f) {
      sim.attach(waist, from + (to - from) * (static_cast<float>(f) / frames));
      world.step(1);
    }
  };
  lift_to(start + Eigen::Vector3f(0, 0, 0.3f), 120);
  EXPECT_TRUE(sim.asleep(towel));
  EXPECT_FALSE(sim.asleep(waist));  // held: never asleep
  const std::vector<Eigen::Vector3f> resting = world.garments()[0].mesh.vertices;
  lift_to(start + Eigen::Vector3f(0, 0, 0.5f), 60);
  EXPECT_EQ(world.garments()[0].mesh.vertices, resting);  // asleep: not a bit moved
  lift_to({-0.5f, 0, 0.5f}, 90);                          // the shorts hang over the towel
  EXPECT_FALSE(sim.asleep(towel));

  sim.release(waist);
  world.step(300);  // the shorts fall on the towel, and both come to rest
  ASSERT_TRUE(sim.asleep(towel));
  const int brush = sim.add_collider({{-1.5f, -0.5f, 0.02f}, {-1.5f, 0.5f, 0.02f}, 0.02f});
  world.step(1);
  EXPECT_TRUE(sim.asleep(towel));  // a collider far away wakes nothing
  sim.move_collider(brush, {{-0.5f, -0.5f, 0.02f}, {-0.5f, 0.5f, 0.02f}, 0.02f});
  EXPECT_FALSE(sim.asleep(towel));
}

TEST(Cloth, BadRequestsAreRefused) {
  const Garment towel = make_garment(GarmentType::towel, 1, coarse());
  EXPECT_THROW(hang(towel, {"left_sleeve_end"}, {{0, 0, 1}}), Error);
  EXPECT_THROW(hang(towel, {"corner_a"}, {}), Error);
  ClothSimulation sim(towel.mesh, ClothParameters{});
  EXPECT_THROW(sim.attach(-1, {0, 0, 0}), Error);
  EXPECT_THROW(sim.set_positions({}), Error);
  EXPECT_THROW(static_cast<void>(sim.asleep(7777777)), Error);
}

}  // namespace
}  // namespace weft::hw_emul
