// Crest refinement at a layer's edge (crest_refinement.hpp, CrestRefineParams::cliff): a garment lying on
// another rises to its hem and drops by its height above the one below. That top is not a fold's.
#include <gtest/gtest.h>

#include <cmath>

#include "weft/core/error.hpp"
#include "weft/engine/pickup/crest_refinement.hpp"

namespace weft {
namespace {

// Heights along x (constant along y): a rounded fold whose crest lies at `crest_x` (1 cm radius seen at
// ≈ 2 mm per px), standing on a layer whose edge at `edge_x` drops `drop` metres to the table.
Image<float> fold_on_a_layer(double crest_x, double edge_x, double drop) {
  Image<float> h(121, 41, 1, 0.0f);
  for (int y = 0; y < h.height(); ++y) {
    for (int x = 0; x < h.width(); ++x) {
      const double d = 0.002 * (x - crest_x);  // metres across
      const double fold = std::max(0.0, 0.01 - d * d / 0.02);
      h.at(x, y) = static_cast<float>(x < edge_x ? drop + fold : fold);
    }
  }
  return h;
}

// A ramp that rises to the layer's edge: its height maximum is the brink of the drop.
Image<float> ramp_to_an_edge(double edge_x, double drop) {
  Image<float> h(121, 41, 1, 0.0f);
  for (int y = 0; y < h.height(); ++y) {
    for (int x = 0; x < h.width(); ++x) h.at(x, y) = x < edge_x ? static_cast<float>(drop + 0.0006 * (x - 30)) : 0.0f;
  }
  return h;
}

// As ramp_to_an_edge, but the edge runs obliquely across the image (x = edge_x + slant·(y − 20)), as a
// garment's hem rarely lies along the fold's direction.
Image<float> ramp_to_an_oblique_edge(double edge_x, double slant, double drop) {
  Image<float> h(121, 41, 1, 0.0f);
  for (int y = 0; y < h.height(); ++y) {
    for (int x = 0; x < h.width(); ++x) {
      h.at(x, y) = x < edge_x + slant * (y - 20) ? static_cast<float>(drop + 0.0006 * (x - 30)) : 0.0f;
    }
  }
  return h;
}

// The pick-up pipeline's threshold (engine::PileGraspParams): 4 mm between samples half a pixel apart.
ridge::CrestRefineParams metric() {
  ridge::CrestRefineParams params;
  params.cliff = 0.004f;
  return params;
}

TEST(CrestCliff, ATopAtALayersEdgeIsDroppedUnlessCliffsAreOff) {
  const Image<float> h = ramp_to_an_edge(62.5, 0.03);
  const ridge::RidgePoint near_edge{60, 20, 0.01f, 4.0f, 1.0f, 0.0f};
  EXPECT_TRUE(ridge::refine_to_crest(h.view(), {near_edge}, metric()).empty());
  // Without the cut the smoothing across the 3 cm drop makes an interior maximum inside the brink.
  const std::vector<ridge::RidgePoint> kept = ridge::refine_to_crest(h.view(), {near_edge});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_LT(kept[0].x + kept[0].offset_x, 62.0);
}

// Averaged ±σ along the fold, an edge at 45° to it falls 3 cm over 2σ across: no steeper between samples
// than a flank. On the line through the point it is still one step, and the brink is still no fold top.
TEST(CrestCliff, ATopAtAnObliqueLayersEdgeIsDroppedToo) {
  const Image<float> h = ramp_to_an_oblique_edge(62.5, 1.0, 0.03);
  const ridge::RidgePoint near_edge{60, 20, 0.01f, 6.0f, 1.0f, 0.0f};
  EXPECT_TRUE(ridge::refine_to_crest(h.view(), {near_edge}, metric()).empty());
}

TEST(CrestCliff, AFoldBesideAnEdgeStillRefinesOntoItsCrest) {
  // The edge lies 6 px beyond the crest, inside the ±2σ window: cut there, the fold's own top remains.
  const Image<float> h = fold_on_a_layer(50.3, 56.5, 0.03);
  const ridge::RidgePoint off_crest{52, 20, 0.01f, 4.0f, 1.0f, 0.0f};
  const std::vector<ridge::RidgePoint> refined = ridge::refine_to_crest(h.view(), {off_crest}, metric());
  ASSERT_EQ(refined.size(), 1u);
  EXPECT_NEAR(refined[0].x + refined[0].offset_x, 50.3, 0.25);
  EXPECT_NEAR(refined[0].normal_x, 1.0f, 1e-3f);
  ridge::CrestRefineParams bad;
  bad.cliff = -0.001f;
  EXPECT_THROW(ridge::refine_to_crest(h.view(), {off_crest}, bad), Error);
}

}  // namespace
}  // namespace weft
