// weft's distance-field ICP against PCL's IterativeClosestPoint on the same clouds: a 10k-vertex source
// moved by a known motion onto a 20k-triangle target (PCL registers to the target's vertices). Both must
// find the motion; weft within 0.1° and 1 mm, PCL (vertex-to-vertex, so limited by the vertex spacing of
// about 1 cm) within 0.5° and 5 mm, and the two within 0.5° and 5 mm of each other.
#include <gtest/gtest.h>

#include <numbers>

#include "weft/core/distance_field.hpp"
#include "weft/engine/registration/fast_sweeping.hpp"
#include "weft/engine/registration/rigid_icp.hpp"
#include "weft/harness/bench/icp_registration_case.hpp"

namespace weft {
namespace {

constexpr double degree = std::numbers::pi / 180;

TEST(IcpPeer, AgreesWithPclIterativeClosestPoint) {
  const harness::IcpRegistrationCase w = harness::icp_registration_case(7, 5 * degree, 0.02);
  const RigidTransform truth{w.motion.rotation.transpose(), -(w.motion.rotation.transpose() * w.motion.translation)};
  const DistanceField field = engine::fast_sweeping_field(w.target, grid_around(w.target, 96, 0.1f));
  engine::IcpOptions options;
  options.max_iterations = 200;
  const engine::IcpResult weft_result = engine::rigid_icp(field, w.source, RigidTransform{}, options);
  const RigidTransform pcl_pose = harness::pcl_icp(w.source, w.target.vertices, 40, 1.0);

  EXPECT_LE(engine::rotation_angle_between(weft_result.transform.rotation, truth.rotation), 0.1 * degree);
  EXPECT_LE((weft_result.transform.translation - truth.translation).norm(), 1e-3f);
  EXPECT_LE(engine::rotation_angle_between(pcl_pose.rotation, truth.rotation), 0.5 * degree);
  EXPECT_LE((pcl_pose.translation - truth.translation).norm(), 5e-3f);
  EXPECT_LE(engine::rotation_angle_between(weft_result.transform.rotation, pcl_pose.rotation), 0.5 * degree);
  EXPECT_LE((weft_result.transform.translation - pcl_pose.translation).norm(), 5e-3f);
}

}  // namespace
}  // namespace weft
