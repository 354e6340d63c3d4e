// hw_emul's truth about a fold: a garment folded as its type should be (folded here by mirroring its mesh,
// no physics) passes; the same garment flat, folded only in part, crumpled, or off the folding area does not.
#include <gtest/gtest.h>

#include "weft/core/error.hpp"
#include "weft/hw_emul/cloth_scenarios.hpp"
#include "weft/hw_emul/fold_truth.hpp"
#include "weft/hw_emul/workcell.hpp"

namespace weft::hw_emul {
namespace {

// The garment's flat mesh, 2 mm above the table, its garment frame's origin at `at` (world x, y).
Garment flat(GarmentType type, const Eigen::Vector2f& at) {
  GarmentOptions options;
  options.vertex_spacing_m = 0.03f;
  Garment g = make_garment(type, 11, options);
  for (auto& v : g.mesh.vertices) v = Eigen::Vector3f(v.x() + at.x(), v.y() + at.y(), 0.002f);
  return g;
}

float landmark(const Garment& g, const char* name, int axis) {
  return g.mesh.vertices[static_cast<std::size_t>(g.landmarks.at(name))][axis];
}

// A g-fold done perfectly: the part beyond `line` along `axis` (the side `beyond` says) mirrored over it,
// one layer higher.
void mirror(Garment& g, int axis, float line, bool beyond_is_greater) {
  for (auto& v : g.mesh.vertices) {
    if ((v[axis] > line) != beyond_is_greater) continue;
    v[axis] = 2 * line - v[axis];
    v.z() += 0.008f;
  }
}

FoldTruth judge(Garment g) {
  WorkcellOptions options;
  options.rest_frames = 0;  // the mesh as made: the truth alone is tested, not the cloth's physics
  Workcell cell({std::move(g)}, options);
  return fold_truth(cell);
}

const Eigen::Vector2f on_area{0.2f, -0.2f};  // inside the layout's folding area

TEST(FoldTruth, AFlatTowelIsNotFolded) {
  const FoldTruth t = judge(flat(GarmentType::towel, on_area));
  EXPECT_TRUE(t.garment_on_area);
  EXPECT_EQ(t.type, GarmentType::towel);
  EXPECT_FALSE(t.folded);
  EXPECT_NE(t.reason.find("corners do not stack"), std::string::npos) << t.reason;
  EXPECT_NEAR(t.footprint_share, 1.0, 0.1);  // flat: its footprint is its area
}

TEST(FoldTruth, ATowelFoldedInQuartersIsFolded) {
  Garment g = flat(GarmentType::towel, on_area);
  mirror(g, 0, (landmark(g, "corner_a", 0) + landmark(g, "corner_d", 0)) / 2, false);  // in half lengthwise
  mirror(g, 1, (landmark(g, "corner_a", 1) + landmark(g, "corner_b", 1)) / 2, true);   // then across
  const FoldTruth t = judge(g);
  EXPECT_TRUE(t.folded) << t.reason;
  EXPECT_LT(t.corner_spread_m, 0.02);
  EXPECT_NEAR(t.footprint_share, 0.25, 0.06);
}

// The same folded towel 10 cm up, as one let go of in the air and judged before it lands, or a heap.
TEST(FoldTruth, AFoldedTowelStandingHighIsNot) {
  Garment g = flat(GarmentType::towel, on_area);
  mirror(g, 0, (landmark(g, "corner_a", 0) + landmark(g, "corner_d", 0)) / 2, false);
  mirror(g, 1, (landmark(g, "corner_a", 1) + landmark(g, "corner_b", 1)) / 2, true);
  for (auto& v : g.mesh.vertices) v.z() += 0.1f;
  const FoldTruth t = judge(g);
  EXPECT_FALSE(t.folded);
  EXPECT_NEAR(t.height_m, 0.118, 0.001);  // 2 mm, two 8 mm layers and the 10 cm
  EXPECT_NE(t.reason.find("stands"), std::string::npos) << t.reason;
}

// Dropped crumpled onto the folding area, a garment can stand as low as a folded one and cover as little
// of the table; its corners do not stack.
TEST(FoldTruth, ACrumpledHeapIsNotFolded) {
  Garment g = drop_and_crumple({flat(GarmentType::shorts, {0, 0})}, 903).front();
  for (auto& v : g.mesh.vertices) v.head<2>() += on_area;
  WorkcellOptions options;
  options.rest_frames = 0;
  Workcell cell({std::move(g)}, options);
  const FoldTruth t = fold_truth(cell);
  EXPECT_TRUE(t.garment_on_area);
  EXPECT_FALSE(t.folded);
  EXPECT_GT(t.corner_spread_m, FoldTruthParams{}.corner_stack_m);  // whatever its height, the corners fail it
}

TEST(FoldTruth, ATShirtFoldedSidesInThenInHalfIsFolded) {
  Garment g = flat(GarmentType::tshirt, on_area);
  const float left = landmark(g, "left_bottom_corner", 0), right = landmark(g, "right_bottom_corner", 0);
  const float middle = (left + right) / 2, quarter = (right - left) / 4;
  mirror(g, 0, middle - quarter, false);  // the left side and its sleeve over the middle
  mirror(g, 0, middle + quarter, true);   // the right side
  mirror(g, 1, (landmark(g, "left_bottom_corner", 1) + landmark(g, "left_shoulder", 1)) / 2, false);  // bottom up
  const FoldTruth t = judge(g);
  EXPECT_TRUE(t.folded) << t.reason;
}

TEST(FoldTruth, ATShirtOnlyFoldedInHalfIsNot) {
  Garment g = flat(GarmentType::tshirt, on_area);
  mirror(g, 1, (landmark(g, "left_bottom_corner", 1) + landmark(g, "left_shoulder", 1)) / 2, false);
  const FoldTruth t = judge(g);
  EXPECT_FALSE(t.folded);
  EXPECT_NE(t.reason.find("corners do not stack"), std::string::npos) << t.reason;
}

TEST(FoldTruth, AGarmentOnThePileAreaIsNotOnTheFoldingArea) {
  const FoldTruth t = judge(flat(GarmentType::shorts, {-0.6f, 0.2f}));
  EXPECT_FALSE(t.folded);
  EXPECT_FALSE(t.garment_on_area);
  EXPECT_FALSE(t.reason.empty());
}

TEST(FoldTruth, ACapHasNoFoldedCorners) { EXPECT_THROW(folded_corner_landmarks(GarmentType::cap), Error); }

}  // namespace
}  // namespace weft::hw_emul
