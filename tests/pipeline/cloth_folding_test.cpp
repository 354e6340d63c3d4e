// Physics apart from perception (issue 17 part 4): the workcell folds a garment laid flat along lines and
// at grasp points taken from hw_emul's own landmarks, and hw_emul's fold truth judges the result — a
// towel in half twice, a T-shirt's sides in (seed 002 §VI, Fig. 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/fold_truth.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {
namespace {

Eigen::Vector2d where(Workcell& cell, const std::string& landmark) {
  return cell.world()
      .simulation()
      .positions()[static_cast<std::size_t>(cell.world().particle(1, landmark))]
      .head<2>()
      .cast<double>();
}

// The cloth's top within 3 cm of a point: how thick the stack is there.
double stack_height(Workcell& cell, const Eigen::Vector2d& at) {
  double top = 0;
  for (const auto& x : cell.world().simulation().positions()) {
    if ((x.head<2>().cast<double>() - at).norm() < 0.03) top = std::max(top, static_cast<double>(x.z()));
  }
  return top;
}

// The loop's g-fold (garment_folding.cpp) at the given points: 2.5 cm inside towards the line, fingertips
// on the table, lifted the stack's height and 2 cm more, carried over the line and let go.
void g_fold(Workcell& cell, std::vector<Eigen::Vector2d> grasps, const Eigen::Vector2d& point,
            const Eigen::Vector2d& direction) {
  std::sort(grasps.begin(), grasps.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  const Eigen::Vector2d d = direction.normalized();
  for (std::size_t arm = 0; arm < grasps.size(); ++arm) {
    const Eigen::Vector2d foot = point + (grasps[arm] - point).dot(d) * d;
    const Eigen::Vector2d at = grasps[arm] + 0.025 * (foot - grasps[arm]).normalized();
    ASSERT_TRUE(cell.grasp_from_pile(static_cast<int>(arm), {at.x(), at.y(), 0}, std::atan2(d.y(), d.x()),
                                     0.02 + stack_height(cell, at)))
        << "arm " << arm;
  }
  cell.fold(point, direction);
  for (int arm = 0; arm < cell.arm_count(); ++arm) cell.gripper(arm).open();
  cell.world().settle();
}

TEST(ClothFolding, ATowelFoldedInHalfTwiceStacksItsCorners) {
  Workcell cell({laid_flat(make_garment(GarmentType::towel, 3), {0, 0.05f})});
  cell.world().settle();
  // The long side (corner_d → corner_a) in half: the c–d edge onto the a–b edge.
  const Eigen::Vector2d a = where(cell, "corner_a"), b = where(cell, "corner_b");
  const Eigen::Vector2d c = where(cell, "corner_c"), d = where(cell, "corner_d");
  g_fold(cell, {c, d}, (a + d) / 2, b - a);
  // Then the folded half across: its far edge (b, with c on it now) onto the a edge.
  const Eigen::Vector2d far = where(cell, "corner_b"), half = 0.5 * (a - d);
  g_fold(cell, {far, far - half}, (a + b) / 2, a - d);
  const FoldTruth truth = fold_truth(cell);
  EXPECT_TRUE(truth.folded) << truth.reason;
  // Four layers: a quarter of the flat area, its corners within a few centimetres (12 cm counts).
  EXPECT_LT(truth.footprint_share, 0.32);
  EXPECT_LT(truth.corner_spread_m, 0.06);
}

// The sides go in, each with its sleeve, and stay. The third fold of the plan, the bottom over the top, is
// not checked: without friction between cloth layers it drags a folded-in sleeve back out (measured: 43 % of
// the flat area covered, over fold truth's 40 %).
TEST(ClothFolding, AT_ShirtsSidesGoInWithTheirSleeves) {
  Workcell cell({laid_flat(make_garment(GarmentType::tshirt, 3), {0, 0.05f})});
  cell.world().settle();
  const Eigen::Vector2d bl = where(cell, "left_bottom_corner"), br = where(cell, "right_bottom_corner");
  const Eigen::Vector2d sl = where(cell, "left_shoulder"), sr = where(cell, "right_shoulder");
  const Eigen::Vector2d bottom = (bl + br) / 2, top = (sl + sr) / 2, up = top - bottom, quarter = (bl - br) / 4;
  // fold_plan.cpp's lines: each side a quarter of the body in, with its sleeve.
  g_fold(cell, {bl, where(cell, "left_sleeve_end_top")}, bottom + quarter, up);
  g_fold(cell, {br, where(cell, "right_sleeve_end_top")}, bottom - quarter, up);
  const Eigen::Vector2d across = quarter.normalized();
  for (const char* end : {"left_sleeve_end", "right_sleeve_end", "left_bottom_corner", "right_bottom_corner"}) {
    // Each lies inside the half body between the two lines now, give or take the 2.5 cm grasp inset.
    EXPECT_LT(std::abs((where(cell, end) - bottom).dot(across)), quarter.norm() + 0.03) << end;
  }
  EXPECT_LT(fold_truth(cell).footprint_share, 0.6);  // a half body wide, from a flat area that counts the sleeves too
}

}  // namespace
}  // namespace weft::hw_emul
