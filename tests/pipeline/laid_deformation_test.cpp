// Seed 002 §VIII's fail-safe as the robot loop judges a lay: a garment stretched between two of its points and
// laid on hw_emul's table is seen by colour against the table without it (it lies too flat for depth), and
// its contour's largest deformation from its type's template (Algorithm 2) is smaller laid by its desired
// points than by others, and over the loop's unfolded_max_deformation_m laid by others. Fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "weft/engine/folding/garment_folding.hpp"
#include "weft/engine/spreading/spreading_plan.hpp"
#include "weft/engine/spreading/table_contour.hpp"
#include "weft/engine/tasks/robot_loop.hpp"
#include "weft/harness/robot/garment_knowledge.hpp"
#include "weft/harness/robot/spread_templates.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/fold_truth.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft {
namespace {

Eigen::Vector3d landmark(hw_emul::Workcell& cell, const std::string& name) {
  const hw_emul::Garment g = cell.world().garments().front();  // garments() is a copy
  return g.mesh.vertices[static_cast<std::size_t>(g.landmarks.at(name))].cast<double>();
}

double enclosed_area(const engine::Contour2& c) {
  double twice = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    twice += c[i].x() * c[(i + 1) % c.size()].y() - c[(i + 1) % c.size()].x() * c[i].y();
  return 0.5 * std::abs(twice);
}

struct Lay {
  bool truth_desired = false;  // hw_emul's truth: laid between a pair of desired points
  double deformation_m = -1;
  double depth_share = -1;  // the area depth alone (cloth 6 mm above the table) sees, over the colour's
};

// The garment of `type` lies flat on the folding area; each arm grasps one landmark where it lies, and the
// two stretch it (as wide as they are apart, within the loop's bounds) and lay it, as the loop does.
Lay lay(hw_emul::GarmentType type, const std::string& a, const std::string& b, std::uint64_t seed) {
  const hw_emul::Garment garment = hw_emul::make_garment(type, seed);
  hw_emul::Workcell empty({hw_emul::laid_flat(garment, {3.0f, 0})});  // the same garment out of view
  const engine::RgbdFrame background = empty.table_camera().capture();
  hw_emul::Workcell cell({hw_emul::laid_flat(garment, {0.34f, 0.05f})});
  EXPECT_TRUE(cell.grasp_from_pile(0, landmark(cell, a), 0.0, 0.0)) << a;
  EXPECT_TRUE(cell.grasp_from_pile(1, landmark(cell, b), 0.0, 0.0)) << b;
  const engine::RobotLoopParams params;
  const double apart = (cell.arm(0).tool_pose().translation() - cell.arm(1).tool_pose().translation()).norm();
  cell.stretch_and_lay_flat(std::clamp(apart, 0.25, params.max_stretch_width_m), params.lay_flat_height_m);

  folding::OutlineParams outline;
  outline.area = cell.folding_area();
  const folding::TableBackground table = folding::learn_table_background(background, cell.table_camera_pose(), outline,
                                                                         engine::FoldingParams{}.background_components);
  const engine::RgbdFrame frame = cell.table_camera().capture();
  const Image<std::uint8_t> mask = folding::garment_mask(frame, table.colours, table.camera, outline);
  const engine::Contour2 contour =
      engine::mask_contour(mask.view(), engine::to_cloud(frame.depth), cell.table_camera_pose(), 240);
  EXPECT_EQ(contour.size(), 240u) << "the laid garment is seen";
  const engine::Contour2 by_depth = engine::table_contour(frame.depth, table.camera.plane, cell.table_camera_pose());
  const std::string name(hw_emul::to_string(type));
  const engine::Contour2 templ = harness::spread_templates({name}, harness::KnowledgeOptions{}.template_seed).at(name);
  Lay out;
  out.truth_desired = hw_emul::fold_truth(cell).laid_at_desired_points;
  out.depth_share = enclosed_area(by_depth) / enclosed_area(contour);
  if (contour.size() == 240u)
    out.deformation_m = engine::plan_spreading(contour, templ, params.spreading).deformation.max_distance_m;
  std::printf("%s laid by %s and %s: largest deformation %.1f cm, depth sees %.3f of it\n", name.c_str(), a.c_str(),
              b.c_str(), 100 * out.deformation_m, out.depth_share);
  return out;
}

const double bound_m = engine::RobotLoopParams{}.unfolded_max_deformation_m;

// Laid by `desired` (a pair of its desired points) the garment lies too flat for depth to see (measured: depth
// sees none of the towel, 0.10 of the T-shirt, where layers lie doubled; checked: under 0.12), and
// closer to its template than laid by `other`, which fails the check.
Lay expect_desired_lay_closer(hw_emul::GarmentType type, std::array<const char*, 2> desired,
                              std::array<const char*, 2> other, std::uint64_t seed) {
  const Lay good = lay(type, desired[0], desired[1], seed);
  EXPECT_TRUE(good.truth_desired);
  EXPECT_GE(good.deformation_m, 0);
  EXPECT_LT(good.depth_share, 0.12) << "laid flat, it is too thin for depth to see";
  const Lay bad = lay(type, other[0], other[1], seed);
  EXPECT_FALSE(bad.truth_desired);
  EXPECT_GT(bad.deformation_m, bound_m);
  EXPECT_LT(good.deformation_m, bad.deformation_m);
  return good;
}

// Measured 2.0 cm against 21.7 cm.
TEST(LaidDeformation, ATowelLaidByAShortEdgeIsUnfoldedAndByADiagonalIsNot) {
  const Lay good =
      expect_desired_lay_closer(hw_emul::GarmentType::towel, {"corner_a", "corner_b"}, {"corner_a", "corner_c"}, 11);
  EXPECT_LT(good.deformation_m, bound_m);
}

// Measured 7.9 cm against 11.1 cm: laid by its shoulders the shirt lies whole, its hem short of the template where
// a corner turned under.
TEST(LaidDeformation, AT_ShirtLaidByItsShouldersIsUnfoldedAndByADiagonalIsNot) {
  const Lay good = expect_desired_lay_closer(hw_emul::GarmentType::tshirt, {"left_shoulder", "right_shoulder"},
                                             {"left_shoulder", "right_bottom_corner"}, 12);
  EXPECT_LT(good.deformation_m, bound_m);
}

}  // namespace
}  // namespace weft
