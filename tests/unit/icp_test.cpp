// Distance-field registration: scaling (eqs. 6–7), the fast-swept field against Embree's exact one, rigid
// ICP on known motions, non-rigid registration on a known smooth deformation, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "weft/core/error.hpp"
#include "weft/engine/registration/exact_closest_points.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/engine/registration/mesh_scaling.hpp"
#include "weft/engine/registration/nonrigid_registration.hpp"
#include "weft/engine/registration/rigid_icp.hpp"
#include "weft/harness/check/icp_cases.hpp"
#include "weft/kernels/icp.hpp"

namespace weft {
namespace {

constexpr double degree = std::numbers::pi / 180;

TriangleMesh moved(const TriangleMesh& mesh, const RigidTransform& t) {
  TriangleMesh out = mesh;
  for (Eigen::Vector3f& v : out.vertices) v = t.rotation * v + t.translation;
  return out;
}

RigidTransform inverse(const RigidTransform& t) {
  return {t.rotation.transpose(), -(t.rotation.transpose() * t.translation)};
}

TEST(MeshScaling, CentreAndSizeFollowTheMesh) {
  const TriangleMesh blob = harness::bumpy_blob(20, 24, 3);
  const engine::MeshSize size = engine::mesh_size(blob);
  const TriangleMesh doubled = engine::scaled_about_centre(blob, size, 2.0);
  const engine::MeshSize size2 = engine::mesh_size(doubled);
  EXPECT_NEAR(size2.size_m, 2 * size.size_m, 1e-6);
  EXPECT_LT((size2.centre - size.centre).norm(), 1e-6);
  EXPECT_NEAR(engine::scale_factor(size2, size), 0.5, 1e-6);
  // A rigid motion moves the centre with the mesh and keeps the size.
  const RigidTransform motion{Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitY()).toRotationMatrix(),
                              Eigen::Vector3f(0.1f, -0.2f, 0.05f)};
  const engine::MeshSize size3 = engine::mesh_size(moved(blob, motion));
  EXPECT_NEAR(size3.size_m, size.size_m, 1e-6);
  EXPECT_LT((size3.centre - (motion.rotation * size.centre.cast<float>() + motion.translation).cast<double>()).norm(),
            1e-6);
  EXPECT_THROW(engine::mesh_size(TriangleMesh{}), Error);
}

TEST(DistanceField, FastSweepingIsWithinBoundOfExact) {
  const TriangleMesh target = harness::bumpy_blob(40, 48, 5);
  const GridSpec grid = grid_around(target, 40, 0.05f);
  const DistanceField fast = engine::fast_sweeping_field(target, grid);
  const DistanceField exact = engine::exact_distance_field(target, grid, 2);
  double worst = 0, sum = 0;
  for (std::size_t i = 0; i < grid.point_count(); ++i) {
    const double excess = fast.distance_m[i] - exact.distance_m[i];
    // Every stored closest point is a true mesh point, so it is never nearer than the exact one.
    ASSERT_GE(excess, -1e-6) << "grid point " << i;
    worst = std::max(worst, excess);
    sum += excess;
  }
  const double mean = sum / static_cast<double>(grid.point_count());
  RecordProperty("max_excess_mm", std::to_string(worst * 1e3));
  RecordProperty("mean_excess_mm", std::to_string(mean * 1e3));
  // Bound: a third of the spacing at worst, a fiftieth on average (measured 0.22 h and 0.017 h: docs/hotpaths/icp.md).
  EXPECT_LE(worst, grid.spacing_m / 3) << "spacing " << grid.spacing_m;
  EXPECT_LE(mean, grid.spacing_m / 50);
}

TEST(DistanceField, SweepingDoesNotDependOnThreads) {
  const TriangleMesh target = harness::bumpy_blob(12, 14, 2);
  const GridSpec grid = grid_around(target, 21, 0.02f);
  engine::FastSweepingOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const DistanceField a = engine::fast_sweeping_field(target, grid, one);
  const DistanceField b = engine::fast_sweeping_field(target, grid, three);
  EXPECT_EQ(a.closest_x, b.closest_x);
  EXPECT_EQ(a.closest_y, b.closest_y);
  EXPECT_EQ(a.closest_z, b.closest_z);
  EXPECT_EQ(a.distance_m, b.distance_m);
}

// Source and target sample the same surface with different tessellations; the source is moved by a known
// motion, which ICP (started from the centre alignment) must undo within 0.1° and 1 mm.
TEST(RigidIcp, RecoversKnownMotions) {
  const TriangleMesh target = harness::bumpy_blob(70, 80, 11);
  const TriangleMesh source = harness::bumpy_blob(45, 50, 11);
  const DistanceField field = engine::fast_sweeping_field(target, grid_around(target, 96, 0.12f));
  harness::CaseRandom random(42);
  for (int trial = 0; trial < 4; ++trial) {
    const RigidTransform motion = harness::random_motion(random, 30 * degree * (trial + 1) / 4, 0.1 * (4 - trial) / 4);
    const TriangleMesh moved_source = moved(source, motion);
    RigidTransform initial;
    initial.translation = (engine::mesh_size(target).centre - engine::mesh_size(moved_source).centre).cast<float>();
    engine::IcpOptions options;
    options.max_iterations = 400;
    const engine::IcpResult r = engine::rigid_icp(field, moved_source.vertices, initial, options);
    const RigidTransform expected = inverse(motion);
    EXPECT_LE(engine::rotation_angle_between(r.transform.rotation, expected.rotation), 0.1 * degree)
        << "trial " << trial << ": " << r.iterations << " iterations, converged " << r.converged;
    EXPECT_LE((r.transform.translation - expected.translation).norm(), 1e-3f) << "trial " << trial;
    EXPECT_LE(r.rms_m, 0.5 * field.grid.spacing_m);
  }
}

TEST(RigidIcp, GridAndExactClosestPointsAgree) {
  const TriangleMesh target = harness::bumpy_blob(60, 64, 8);
  const TriangleMesh source = harness::bumpy_blob(40, 44, 8);
  const DistanceField field = engine::fast_sweeping_field(target, grid_around(target, 96, 0.12f));
  const engine::ExactClosestPoints exact(target);
  harness::CaseRandom random(5);
  const TriangleMesh moved_source = moved(source, harness::random_motion(random, 20 * degree, 0.05));
  engine::IcpOptions options;
  options.max_iterations = 60;
  const engine::IcpResult grid_result = engine::rigid_icp(field, moved_source.vertices, RigidTransform{}, options);
  const engine::IcpResult exact_result = engine::rigid_icp(exact, moved_source.vertices, RigidTransform{}, options, 2);
  EXPECT_LE(engine::rotation_angle_between(grid_result.transform.rotation, exact_result.transform.rotation),
            0.1 * degree);
  EXPECT_LE((grid_result.transform.translation - exact_result.transform.translation).norm(), 1e-3f);
}

// The target is the source deformed by a smooth field of a few millimetres; S̄ is the source itself.
TEST(NonrigidRegistration, LowersFitOnAKnownDeformation) {
  const TriangleMesh source = harness::bumpy_blob(18, 24, 4);
  TriangleMesh target = source;
  for (Eigen::Vector3f& v : target.vertices) {
    const float bulge = 0.008f * std::sin(9.0f * v.x()) * std::cos(7.0f * v.y());
    v += bulge * v.normalized();
  }
  const DistanceField field = engine::fast_sweeping_field(target, grid_around(target, 80, 0.05f));
  const engine::NonrigidResult r = engine::register_nonrigid(source, field);
  EXPECT_LT(r.after.fit, 0.3 * r.before.fit) << "E_fit " << r.before.fit << " -> " << r.after.fit;
  EXPECT_LT(r.after.total, r.before.total);
  EXPECT_GT(r.iterations, 0);
  // The deformation stays modest: no vertex moves more than three bulge heights.
  for (std::size_t i = 0; i < source.vertices.size(); ++i) {
    EXPECT_LT((r.mesh.vertices[i] - source.vertices[i]).norm(), 0.024f);
  }
  const engine::NonrigidEnergy recomputed = engine::nonrigid_energy(r.mesh, source, field, {});
  EXPECT_NEAR(recomputed.total, r.after.total, 1e-9 + 1e-6 * r.after.total);
}

TEST(IcpInput, BadInputIsAnError) {
  EXPECT_THROW(grid_around(harness::bumpy_blob(4, 5, 1), 1, 0.0f), Error);
  EXPECT_THROW(grid_around(harness::bumpy_blob(4, 5, 1), 8, -1.0f), Error);
  const TriangleMesh blob = harness::bumpy_blob(6, 7, 1);
  DistanceField field = engine::fast_sweeping_field(blob, grid_around(blob, 9, 0.01f));
  icp::Correspondences c;
  RigidTransform bad;
  bad.translation.x() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(icp::correspond(field, blob.vertices, bad, c), Error);
  field.closest_x.pop_back();
  EXPECT_THROW(icp::correspond(field, blob.vertices, RigidTransform{}, c), Error);
  EXPECT_THROW(engine::fast_sweeping_field(TriangleMesh{{Eigen::Vector3f::Zero()}, {}, {}}, field.grid), Error);
  engine::NonrigidOptions negative;
  negative.kappa = -1;
  EXPECT_THROW(
      engine::register_nonrigid(blob, engine::fast_sweeping_field(blob, grid_around(blob, 9, 0.01f)), negative), Error);
}

}  // namespace
}  // namespace weft
