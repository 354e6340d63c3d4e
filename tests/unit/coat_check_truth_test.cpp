// hw_emul's coat-check pieces (seed 004 §V-B): the cap dropped on the table, the rim its truth is judged
// against, and the boundary truth's tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "weft/core/error.hpp"
#include "weft/hw_emul/cap_drop.hpp"
#include "weft/hw_emul/coat_check_truth.hpp"

namespace weft::hw_emul {
namespace {

TEST(CapRim, IsOneClosedLoopOfNeighbouringVertices) {
  const Garment cap = make_garment(GarmentType::cap, 4);
  const std::vector<int> rim = rim_vertices(cap.mesh);
  ASSERT_GE(rim.size(), 12u);
  EXPECT_EQ(std::set<int>(rim.begin(), rim.end()).size(), rim.size());
  // The cap is made with its rim at z = 0: every rim vertex is there, and consecutive ones are one mesh
  // spacing apart round the 2πr circle.
  const double step = 2 * 3.14159265 * cap.mesh.vertices[static_cast<std::size_t>(rim[0])].head<2>().norm() /
                      static_cast<double>(rim.size());
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const Eigen::Vector3f a = cap.mesh.vertices[static_cast<std::size_t>(rim[i])];
    const Eigen::Vector3f b = cap.mesh.vertices[static_cast<std::size_t>(rim[(i + 1) % rim.size()])];
    EXPECT_NEAR(a.z(), 0, 1e-6);
    EXPECT_NEAR((a - b).norm(), step, 0.1 * step);
  }
  EXPECT_TRUE(std::find(rim.begin(), rim.end(), cap.landmarks.at("rim_front")) != rim.end());
}

TEST(CapRim, AMeshWithoutAnOpeningHasNone) {
  TriangleMesh tetrahedron;
  tetrahedron.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetrahedron.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_THROW(rim_vertices(tetrahedron), Error);
}

TEST(DroppedCap, LiesStillOnTheTableAndIsTheSameForTheSameSeed) {
  const Garment cap = make_garment(GarmentType::cap, 7);
  const Garment a = dropped_cap(cap, {0.1f, 0.2f}, 5), b = dropped_cap(cap, {0.1f, 0.2f}, 5);
  ASSERT_EQ(a.mesh.vertices.size(), cap.mesh.vertices.size());
  EXPECT_TRUE(std::equal(a.mesh.vertices.begin(), a.mesh.vertices.end(), b.mesh.vertices.begin()));
  Eigen::Vector3f lo = a.mesh.vertices[0], hi = lo, mean = Eigen::Vector3f::Zero();
  for (const auto& v : a.mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v), mean += v;
  mean /= static_cast<float>(a.mesh.vertices.size());
  EXPECT_GT(lo.z(), -0.005f);  // on the table, not through it
  EXPECT_LT(hi.z(), 0.2f);     // fallen, not floating 50 cm up
  EXPECT_NEAR(mean.x(), 0.1f, 0.15f);
  EXPECT_NEAR(mean.y(), 0.2f, 0.15f);
  EXPECT_EQ(a.rest_vertices, cap.mesh.vertices);  // the cloth returns to the cap as made
  const Garment other = dropped_cap(cap, {0.1f, 0.2f}, 6);
  EXPECT_FALSE(std::equal(a.mesh.vertices.begin(), a.mesh.vertices.end(), other.mesh.vertices.begin()));
  EXPECT_NEAR(opening_heading(a).norm(), 1, 1e-9);
  EXPECT_THROW(dropped_cap(cap, {0, 0}, 1, 0.01f), Error);
}

TEST(BoundaryTruth, AcceptsTheRimAndRejectsAPolygonBesideIt) {
  const ClothWorld world({make_garment(GarmentType::cap, 3)});
  const std::vector<int> rim = rim_vertices(world.simulation().mesh());
  std::vector<Eigen::Vector3d> on_rim, beside;
  for (std::size_t i = 0; i < rim.size(); i += 3) {
    on_rim.push_back(world.simulation().positions()[static_cast<std::size_t>(rim[i])].cast<double>());
    beside.push_back(on_rim.back() + Eigen::Vector3d(0, 0, 0.05));  // 5 cm up the cap's side
  }
  const BoundaryTruth good = boundary_truth(world, on_rim);
  EXPECT_TRUE(good.perceived) << good.reason;
  EXPECT_LT(good.max_m, 1e-6);
  EXPECT_DOUBLE_EQ(good.rim_covered, 1.0);  // it runs round the whole rim
  std::vector<Eigen::Vector3d> part(on_rim.begin(), on_rim.begin() + 3);
  const BoundaryTruth partial = boundary_truth(world, part);
  EXPECT_TRUE(partial.perceived);  // on the rim, if along a part of it only
  EXPECT_GT(partial.rim_covered, 0.1);
  EXPECT_LT(partial.rim_covered, 0.6);
  const BoundaryTruth bad = boundary_truth(world, beside);
  EXPECT_FALSE(bad.perceived);
  EXPECT_NEAR(bad.mean_m, 0.05, 0.005);
  EXPECT_EQ(bad.rim_covered, 0);  // 5 cm off, beyond the 4 cm a corner may be
  EXPECT_FALSE(boundary_truth(world, {}).perceived);
}

}  // namespace
}  // namespace weft::hw_emul
