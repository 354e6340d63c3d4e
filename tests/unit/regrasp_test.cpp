// The regrasp objective (seed 003 eqs. 2–5), the choice of the next regrasp point, its mapping through a
// registration onto the reconstruction, and the convergence test f > ξ, on hw_emul's sweater and its landmarks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "weft/core/error.hpp"
#include "weft/engine/registration/registration.hpp"
#include "weft/engine/regrasp/regrasp_objective.hpp"
#include "weft/engine/regrasp/regrasp_point.hpp"
#include "weft/hw_emul/garment.hpp"

namespace weft {
namespace {

struct SweaterAnchors {
  hw_emul::Garment garment;
  std::map<std::string, int> index;  // landmark name → index into S_g
  engine::AnchorPoints anchors;
  engine::RegraspGoal goal;  // the elbows, as the paper sets them for sweaters
};

SweaterAnchors sweater(double sigma = 0.05) {
  SweaterAnchors s{hw_emul::make_garment(hw_emul::GarmentType::sweater, 7), {}, {}, {}};
  std::vector<int> vertices;
  for (const auto& [name, vertex] : s.garment.landmarks) {
    s.index[name] = static_cast<int>(vertices.size());
    vertices.push_back(vertex);
  }
  s.anchors = engine::anchors_at(s.garment.mesh, vertices);
  s.goal.left_uv = s.anchors.uv[s.index.at("left_elbow")];
  s.goal.right_uv = s.anchors.uv[s.index.at("right_elbow")];
  s.goal.sigma_left = s.goal.sigma_right = sigma;
  return s;
}

engine::GraspProbabilities certain(const SweaterAnchors& s, const std::string& left, const std::string& right) {
  const auto n = static_cast<Eigen::Index>(s.anchors.uv.size());
  engine::GraspProbabilities p = engine::GraspProbabilities::Zero(n, n);
  p(s.index.at(left), s.index.at(right)) = 1;
  return p;
}

TEST(RegraspObjective, PeaksAtTheDesiredConfiguration) {
  const SweaterAnchors s = sweater();
  ASSERT_GE(s.anchors.uv.size(), 6u);
  const double peak = engine::peak_regrasp_objective(s.goal);
  const double at_goal = engine::regrasp_objective(s.anchors, s.goal, certain(s, "left_elbow", "right_elbow"));
  EXPECT_NEAR(at_goal, peak, 1e-9 * peak);
  // Every other certain configuration scores lower (eq. 2 is a product of Gaussians centred on the goal).
  for (const auto& [l, li] : s.index)
    for (const auto& [r, ri] : s.index) {
      if (l == "left_elbow" && r == "right_elbow") continue;
      EXPECT_LT(engine::regrasp_objective(s.anchors, s.goal, certain(s, l, r)), at_goal) << l << " / " << r;
    }
  // The hands are not interchangeable: crossed elbows score far below.
  EXPECT_LT(engine::regrasp_objective(s.anchors, s.goal, certain(s, "right_elbow", "left_elbow")), 1e-3 * peak);
}

TEST(RegraspObjective, IsTheProbabilityWeightedSumOfEq3) {
  const SweaterAnchors s = sweater(0.2);
  const engine::GraspProbabilities a = certain(s, "left_elbow", "chest"),
                                   b = certain(s, "left_shoulder", "right_elbow");
  const double fa = engine::regrasp_objective(s.anchors, s.goal, a);
  const double fb = engine::regrasp_objective(s.anchors, s.goal, b);
  EXPECT_NEAR(engine::regrasp_objective(s.anchors, s.goal, 0.3 * a + 0.7 * b), 0.3 * fa + 0.7 * fb, 1e-9 * (fa + fb));
  // Each certain entry is eq. (2) itself: the score table.
  const Eigen::MatrixXd table = engine::log_score_table(s.anchors, s.goal);
  EXPECT_NEAR(std::log(fa), table(s.index.at("left_elbow"), s.index.at("chest")), 1e-9);
}

TEST(RegraspObjective, LogFormDoesNotUnderflow) {
  const SweaterAnchors s = sweater(0.002);  // σ so small that f of a far configuration is below 1e-308
  const engine::GraspProbabilities far = certain(s, "right_sleeve_end", "left_sleeve_end");
  EXPECT_EQ(engine::regrasp_objective(s.anchors, s.goal, far), 0.0);
  const double log_f = engine::log_regrasp_objective(s.anchors, s.goal, far);
  EXPECT_TRUE(std::isfinite(log_f));
  EXPECT_LT(log_f, -700);
  EXPECT_FALSE(engine::regrasp_converged(log_f, 1e-300));
}

TEST(RegraspObjective, ConvergesOnlyNearTheGoal) {
  const SweaterAnchors s = sweater();
  const double xi = 0.5 * engine::peak_regrasp_objective(s.goal);
  const auto log_f = [&](const engine::GraspProbabilities& p) {
    return engine::log_regrasp_objective(s.anchors, s.goal, p);
  };
  EXPECT_TRUE(engine::regrasp_converged(log_f(certain(s, "left_elbow", "right_elbow")), xi));
  EXPECT_FALSE(engine::regrasp_converged(log_f(certain(s, "left_elbow", "chest")), xi));
  // An uncertain recognition of the right configuration is not yet converged.
  const engine::GraspProbabilities unsure =
      0.4 * certain(s, "left_elbow", "right_elbow") + 0.6 * certain(s, "left_shoulder", "waist_right");
  EXPECT_FALSE(engine::regrasp_converged(log_f(unsure), xi));
  EXPECT_THROW(engine::regrasp_converged(0.0, 0.0), Error);
  EXPECT_THROW(engine::regrasp_converged(0.0, std::numeric_limits<double>::infinity()), Error);
}

TEST(RegraspChoice, RegraspsTheHandThatIsOffItsTarget) {
  const SweaterAnchors s = sweater();
  engine::RegraspChoice c = engine::choose_regrasp(s.anchors, s.goal, certain(s, "left_elbow", "chest"));
  EXPECT_EQ(c.hand, engine::Hand::right);
  EXPECT_EQ(c.anchor, s.index.at("right_elbow"));
  EXPECT_EQ(c.reference_vertex, s.garment.landmarks.at("right_elbow"));
  EXPECT_NEAR(c.log_objective, std::log(engine::peak_regrasp_objective(s.goal)), 1e-9);

  c = engine::choose_regrasp(s.anchors, s.goal, certain(s, "waist_left", "right_elbow"));
  EXPECT_EQ(c.hand, engine::Hand::left);
  EXPECT_EQ(c.anchor, s.index.at("left_elbow"));
}

TEST(RegraspChoice, NeverTakesThePointTheOtherHandHolds) {
  SweaterAnchors s = sweater();
  s.goal.right_uv = s.goal.left_uv;  // both targets on one point: the free hand must go elsewhere
  const engine::RegraspChoice c = engine::choose_regrasp(s.anchors, s.goal, certain(s, "left_elbow", "chest"));
  EXPECT_EQ(c.hand, engine::Hand::right);
  EXPECT_NE(c.anchor, s.index.at("left_elbow"));
}

// A rigidly moved copy of the sweater stands for the reconstruction; registering the reference to it and
// mapping the chosen anchor must land on the moved copy of the same landmark.
TEST(RegraspChoice, MapsThroughTheRegistrationToTheReconstruction) {
  SweaterAnchors s = sweater();
  // Drape the flat sweater over a cylinder, as a hanging one is curved: a flat sheet would leave ICP free to
  // slide in its plane.
  for (Eigen::Vector3f& v : s.garment.mesh.vertices) v.z() += 0.5f * v.x() * v.x() + 0.2f * v.y() * v.y();
  const RigidTransform motion{Eigen::AngleAxisf(0.15f, Eigen::Vector3f(0.2f, 0.3f, 1).normalized()).toRotationMatrix(),
                              Eigen::Vector3f(0.05f, -0.03f, 0.02f)};
  TriangleMesh reconstruction = s.garment.mesh;
  for (Eigen::Vector3f& v : reconstruction.vertices) v = motion.rotation * v + motion.translation;
  engine::RegistrationOptions options;
  options.grid_resolution = 64;
  options.icp.max_iterations = 100;
  const engine::RegistrationResult reg = engine::register_meshes(s.garment.mesh, reconstruction, options);

  const engine::RegraspChoice c = engine::choose_regrasp(s.anchors, s.goal, certain(s, "left_elbow", "chest"));
  const engine::ReconstructionPoint point =
      engine::map_to_reconstruction(reg.registered, c.reference_vertex, reconstruction);
  const Eigen::Vector3f truth = reconstruction.vertices[s.garment.landmarks.at("right_elbow")];
  const float registered_error = (reg.registered.vertices[c.reference_vertex] - truth).norm();
  // Under half the 2 cm mesh spacing, so the nearest reconstruction vertex is the elbow itself.
  EXPECT_LT(registered_error, 0.01f);
  EXPECT_EQ(point.vertex, s.garment.landmarks.at("right_elbow"));
  EXPECT_LE(point.distance_m, registered_error);
}

TEST(RegraspObjective, BadInputIsAnError) {
  const SweaterAnchors s = sweater();
  const auto n = static_cast<Eigen::Index>(s.anchors.uv.size());
  const engine::GraspProbabilities good = certain(s, "left_elbow", "chest");
  EXPECT_THROW(engine::regrasp_objective(s.anchors, s.goal, engine::GraspProbabilities::Zero(n, n + 1)), Error);
  EXPECT_THROW(engine::regrasp_objective(s.anchors, s.goal, 2 * good), Error);
  engine::GraspProbabilities negative = good;
  negative(0, 0) = -0.5, negative(1, 1) = 0.5;
  EXPECT_THROW(engine::regrasp_objective(s.anchors, s.goal, negative), Error);
  engine::GraspProbabilities nan = good;
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(engine::regrasp_objective(s.anchors, s.goal, nan), Error);
  engine::RegraspGoal bad_sigma = s.goal;
  bad_sigma.sigma_left = 0;
  EXPECT_THROW(engine::regrasp_objective(s.anchors, bad_sigma, good), Error);

  TriangleMesh no_uv = s.garment.mesh;
  no_uv.uv.clear();
  EXPECT_THROW(engine::anchors_at(no_uv, {0, 1}), Error);
  EXPECT_THROW(engine::anchors_at(s.garment.mesh, {}), Error);
  EXPECT_THROW(engine::anchors_at(s.garment.mesh, {0, 0}), Error);
  EXPECT_THROW(engine::anchors_at(s.garment.mesh, {static_cast<int>(s.garment.mesh.vertices.size())}), Error);

  EXPECT_THROW(engine::map_to_reconstruction(s.garment.mesh, -1, s.garment.mesh), Error);
  EXPECT_THROW(engine::map_to_reconstruction(s.garment.mesh, 0, TriangleMesh{}), Error);
  const engine::AnchorPoints one = engine::anchors_at(s.garment.mesh, {0});
  EXPECT_THROW(engine::choose_regrasp(one, s.goal, Eigen::MatrixXd::Ones(1, 1)), Error);
}

}  // namespace
}  // namespace weft
