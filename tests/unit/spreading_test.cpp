// Seed 002 §V's contour analysis on synthetic shapes: IDSC is invariant to the shape's pose and scale and to
// where the contour starts, matching recovers a known correspondence, and a towel with a folded corner gets
// a stroke towards the missing corner while a spread one gets none.
#include <gtest/gtest.h>

#include <omp.h>
#include <cmath>
#include <numbers>
#include <numeric>

#include "weft/core/error.hpp"
#include "weft/engine/spreading/contour_matching.hpp"
#include "weft/engine/spreading/idsc.hpp"
#include "weft/engine/spreading/spreading_plan.hpp"
#include "weft/engine/spreading/table_contour.hpp"

namespace {

using Eigen::Vector2d;
using weft::engine::Contour2;

// A T-shirt's flat outline, counter-clockwise (metres): hem, sides, sleeves, shoulders, neck.
Contour2 tshirt_corners() {
  return {{-0.25, 0.0}, {0.25, 0.0},   {0.25, 0.45},  {0.40, 0.38},  {0.47, 0.52},  {0.22, 0.68}, {0.08, 0.68},
          {0.0, 0.63},  {-0.08, 0.68}, {-0.22, 0.68}, {-0.47, 0.52}, {-0.40, 0.38}, {-0.25, 0.45}};
}

Contour2 towel_corners() { return {{0, 0}, {0.6, 0}, {0.6, 0.4}, {0, 0.4}}; }

// The towel with its corner (0.6, 0.4) folded over onto the towel along the line through (0.45, 0.4) and
// (0.6, 0.25): the outline loses the corner's triangle.
Contour2 folded_towel_corners() { return {{0, 0}, {0.6, 0}, {0.6, 0.25}, {0.45, 0.4}, {0, 0.4}}; }

Contour2 moved(const Contour2& c, double angle, double scale, const Vector2d& shift) {
  const Eigen::Rotation2Dd r(angle);
  Contour2 out;
  for (const auto& p : c) out.push_back(scale * (r * p) + shift);
  return out;
}

Contour2 rotated_start(const Contour2& c, int by) {
  Contour2 out(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out[i] = c[(i + static_cast<std::size_t>(by)) % c.size()];
  return out;
}

double mean_chi_square(const weft::engine::IdscDescriptors& a, const weft::engine::IdscDescriptors& b, int shift) {
  double sum = 0;
  for (int i = 0; i < a.points; ++i) sum += weft::engine::chi_square(a.at(i), b.at((i + shift) % b.points), a.bins);
  return sum / a.points;
}

TEST(Idsc, HistogramsAreNormalizedAndEqualShapesCostNothing) {
  const auto d = weft::engine::idsc(weft::engine::resample_closed(tshirt_corners(), 120));
  ASSERT_EQ(d.points, 120);
  ASSERT_EQ(d.bins, 60);
  for (int i = 0; i < d.points; ++i) {
    EXPECT_NEAR(std::accumulate(d.at(i), d.at(i) + d.bins, 0.0), 1.0, 1e-5) << i;
    EXPECT_EQ(weft::engine::chi_square(d.at(i), d.at(i), d.bins), 0.0);
  }
}

TEST(Idsc, InvariantToRotationScaleTranslationAndStartPoint) {
  const Contour2 shape = weft::engine::resample_closed(tshirt_corners(), 120);
  const auto base = weft::engine::idsc(shape);
  // Resampling commutes with a similarity, so these are the same points moved; only the rasterized
  // visibility test sees them differently.
  const auto turned = weft::engine::idsc(moved(shape, 2.1, 1.7, {3.0, -1.0}));
  EXPECT_LT(mean_chi_square(base, turned, 0), 0.005);  // bin edges: log distances, float rounding
  const auto shifted = weft::engine::idsc(rotated_start(shape, 37));
  EXPECT_LT(mean_chi_square(base, shifted, 120 - 37), 1e-9);
  // … yet tells a T-shirt from a towel.
  const auto towel = weft::engine::idsc(weft::engine::resample_closed(towel_corners(), 120));
  EXPECT_GT(mean_chi_square(base, towel, 0), 5 * mean_chi_square(base, turned, 0));
}

TEST(Idsc, InnerDistanceGoesAroundAConcavity) {
  // Across the gap between sleeve and body the straight line leaves the shape: the inner distance is longer.
  const Contour2 shape = weft::engine::resample_closed(tshirt_corners(), 240);
  const auto d = weft::engine::inner_distances(shape);
  int sleeve = 0, side = 0;  // the contour points nearest to the sleeve's underside and the body's side
  for (int i = 0; i < 240; ++i) {
    if ((shape[i] - Vector2d(0.40, 0.39)).norm() < (shape[sleeve] - Vector2d(0.40, 0.39)).norm()) sleeve = i;
    if ((shape[i] - Vector2d(0.25, 0.30)).norm() < (shape[side] - Vector2d(0.25, 0.30)).norm()) side = i;
  }
  EXPECT_GT(d.at(sleeve, side), 1.2 * (shape[sleeve] - shape[side]).norm());
  EXPECT_NEAR(d.at(0, 1), (shape[1] - shape[0]).norm(), 1e-12);
  EXPECT_EQ(d.at(5, 9), d.at(9, 5));
}

TEST(Idsc, SameBitsAtAnyThreadCount) {
  const Contour2 shape = weft::engine::resample_closed(folded_towel_corners(), 150);
  omp_set_num_threads(1);
  const auto one = weft::engine::idsc(shape);
  const auto match_one = weft::engine::match_contours(one, one);
  omp_set_num_threads(3);
  const auto three = weft::engine::idsc(shape);
  const auto match_three = weft::engine::match_contours(three, three);
  EXPECT_EQ(one.histograms, three.histograms);
  EXPECT_EQ(match_one.partner, match_three.partner);
  EXPECT_EQ(match_one.cost, match_three.cost);
}

TEST(ContourMatching, RecoversAKnownCorrespondence) {
  const Contour2 templ = weft::engine::resample_closed(tshirt_corners(), 120);
  const int offset = 53;
  const Contour2 garment = moved(rotated_start(templ, offset), -0.7, 0.8, {0.2, 0.5});
  const auto match = weft::engine::match_contours(weft::engine::idsc(garment), weft::engine::idsc(templ));
  ASSERT_EQ(match.partner.size(), 120u);
  int right = 0;
  for (int i = 0; i < 120; ++i) {
    const int expected = (i + offset) % 120;
    const int off = std::abs(match.partner[static_cast<std::size_t>(i)] - expected);
    if (std::min(off, 120 - off) <= 1) ++right;
  }
  EXPECT_GE(right, 114) << "of 120 points matched within one point";
  const auto plan = weft::engine::plan_spreading(garment, templ);
  EXPECT_FALSE(plan.stroke.has_value()) << "max deformation " << plan.deformation.max_distance_m;
  EXPECT_NEAR(plan.transform.linear().determinant(), 0.64, 0.01);  // scale 0.8
}

TEST(SpreadingPlan, AFoldedCornerGetsAStrokeTowardsIt) {
  const Contour2 templ = weft::engine::resample_closed(moved(towel_corners(), 0.4, 0.9, {1, 1}), 240);
  const Contour2 garment = weft::engine::resample_closed(folded_towel_corners(), 240);
  const auto plan = weft::engine::plan_spreading(garment, templ);
  ASSERT_TRUE(plan.deformation.found);
  ASSERT_TRUE(plan.stroke.has_value());
  const Vector2d corner(0.6, 0.4), fold_middle(0.525, 0.325);
  // The window sits on the fold, v_m points out to the missing corner, and the brush runs towards it.
  EXPECT_LT((plan.deformation.centroid - fold_middle).norm(), 0.05);
  const Vector2d sweep = plan.stroke->end - plan.stroke->start;
  const Vector2d towards = corner - plan.stroke->start;
  EXPECT_GT(sweep.normalized().dot(towards.normalized()), std::cos(std::numbers::pi / 6));
  EXPECT_LT((plan.stroke->end - corner).norm(), (plan.stroke->start - corner).norm());
  // Eq. (10): the holding arm behind the start on the same line, d_h away.
  EXPECT_NEAR((plan.stroke->hold - plan.stroke->start).norm(), 0.15, 1e-9);
  EXPECT_NEAR(sweep.normalized().dot((plan.stroke->start - plan.stroke->hold).normalized()), 1.0, 1e-9);
  // The spread towel needs no stroke.
  const auto spread = weft::engine::plan_spreading(weft::engine::resample_closed(towel_corners(), 240), templ);
  EXPECT_FALSE(spread.stroke.has_value()) << spread.deformation.max_distance_m;
}

// A garment 15 % longer than its template (and turned) is fitted whole; one 60 % longer is fitted no more than
// 25 % longer, so it stays deformed (a garment folded in half must not look like a shorter one).
TEST(SpreadingPlan, TheTemplateStretchesToTheGarmentsProportionsWithinABound) {
  const Contour2 templ = weft::engine::resample_closed({{0, 0}, {0.6, 0}, {0.6, 0.4}, {0, 0.4}}, 240);
  const auto stretched = [&](double along_y) {
    Contour2 c;
    for (const Vector2d& p : templ) c.push_back(Eigen::Rotation2Dd(0.3) * Vector2d(p.x(), along_y * p.y()));
    return c;
  };
  std::vector<int> same(240);
  for (int i = 0; i < 240; ++i) same[static_cast<std::size_t>(i)] = i;
  const Contour2 longer = stretched(1.15), much_longer = stretched(1.6);
  const Eigen::Affine2d fit = weft::engine::similarity_from_matches(longer, templ, same);
  for (int i = 0; i < 240; i += 7)
    EXPECT_LT((fit * templ[static_cast<std::size_t>(i)] - longer[static_cast<std::size_t>(i)]).norm(),
              1e-4);  // 4 alternations settle within 0.1 mm
  weft::engine::SimilarityParams paper;
  paper.max_proportion_change = 1;  // the paper's similarity leaves the proportions as a deformation
  const Eigen::Affine2d rigid = weft::engine::similarity_from_matches(longer, templ, same, paper);
  EXPECT_GT((rigid * templ[0] - longer[0]).norm(), 0.005);
  const Eigen::Affine2d bounded = weft::engine::similarity_from_matches(much_longer, templ, same);
  const double ratio = (bounded.linear() * Vector2d(0, 1)).norm() / (bounded.linear() * Vector2d(1, 0)).norm();
  EXPECT_NEAR(ratio, 1.25, 1e-6);
}

// A template inside the garment everywhere leaves nothing to brush out; one outside it everywhere is the
// garment's deformation, as far as its points are apart (a 0.8 m square against 0.85 and 1.15 of it).
TEST(SpreadingPlan, OnlyClothMissingFromTheTemplateCountsAsDeformed) {
  const Contour2 garment = weft::engine::resample_closed({{0, 0}, {0.8, 0}, {0.8, 0.8}, {0, 0.8}}, 240);
  const auto scaled = [&](double s) {
    Contour2 c;
    for (const Vector2d& p : garment) c.push_back(Vector2d(0.4, 0.4) + s * (p - Vector2d(0.4, 0.4)));
    return c;
  };
  const auto inside = weft::engine::largest_deformation(garment, scaled(0.85));
  EXPECT_FALSE(inside.found);
  EXPECT_EQ(inside.max_distance_m, 0);
  const auto outside = weft::engine::largest_deformation(garment, scaled(1.15));
  ASSERT_TRUE(outside.found);
  EXPECT_NEAR(outside.max_distance_m, 0.15 * 0.4 * std::sqrt(2.0), 1e-9);  // at a corner
  EXPECT_GT(outside.mean_vector.dot(outside.centroid - Vector2d(0.4, 0.4)), 0) << "v_m points out";
}

TEST(SpreadingPlan, EquationsEightToTen) {
  weft::engine::Deformation d;
  d.found = true;
  d.centroid = {1, 0};
  d.mean_vector = {0.1, 0.1};
  const auto s = weft::engine::spreading_stroke(d, {0, 0}, 0.2);
  EXPECT_TRUE(s.end.isApprox(Vector2d(1.1, 0.1)));
  EXPECT_TRUE(s.start.isApprox(Vector2d(1 - std::sqrt(0.02), 0)));
  EXPECT_NEAR((s.hold - s.start).norm(), 0.2, 1e-12);
}

TEST(TableContour, ResamplesEvenlyAndTurnsCounterClockwise) {
  const Contour2 square = weft::engine::resample_closed({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 8);  // clockwise
  ASSERT_EQ(square.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_NEAR((square[(i + 1) % 8] - square[i]).norm(), 0.5, 1e-12);
  const Contour2 ccw = weft::engine::counter_clockwise(square);
  EXPECT_TRUE(ccw[0].isApprox(square[0]));
  EXPECT_TRUE(ccw[1].isApprox(square[7]));
  weft::Image<std::uint8_t> mask(9, 7, 1);
  for (int y = 2; y <= 4; ++y) {
    for (int x = 1; x <= 6; ++x) mask.at(x, y) = 1;
  }
  mask.at(8, 0) = 1;  // a lone pixel is not the largest region
  const auto border = weft::engine::outer_border(mask.view());
  EXPECT_EQ(border.size(), 14u);  // the 6 × 3 block's 2·(5 + 2) border pixels
  for (const auto& p : border) EXPECT_TRUE(p.x() >= 1 && p.x() <= 6 && p.y() >= 2 && p.y() <= 4);
}

// A camera 1 m straight above the table (world z = 0) sees two cloth blobs 2 cm high: the larger on the
// right, the smaller on the left. C_g is the larger one's border, or the left one's when the area (the
// robot's folding area) leaves the right one out.
TEST(TableContour, AnAreaKeepsOnlyTheClothInsideIt) {
  weft::engine::DepthFrame frame;
  frame.camera = weft::CameraIntrinsics{100, 100, 63.5, 31.5, 128, 64};
  frame.depth = weft::Image<std::uint16_t>(128, 64, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; ++x) {
      const bool left = x >= 10 && x <= 30 && y >= 10 && y <= 30, right = x >= 60 && x <= 100 && y >= 10 && y <= 40;
      frame.depth.at(x, y) = left || right ? 980 : 1000;
    }
  }
  const weft::engine::TablePlane table{0, 0, -1, 1.0f, 128 * 64};  // z = 1 m in the camera frame
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();          // camera x = world x, y = −y, z = −z
  down.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  down.translation() = Eigen::Vector3d(0, 0, 1);
  weft::engine::TableContourParams params;
  params.points = 40;
  const Contour2 whole = weft::engine::table_contour(frame, table, down, params);
  ASSERT_EQ(whole.size(), 40u);
  for (const auto& p : whole) EXPECT_GT(p.x(), -0.1) << "the larger blob, on the right";
  params.area = Eigen::AlignedBox2d(Vector2d(-1, -1), Vector2d(-0.2, 1));
  const Contour2 left = weft::engine::table_contour(frame, table, down, params);
  ASSERT_EQ(left.size(), 40u);
  for (const auto& p : left) EXPECT_LT(p.x(), -0.2);
  params.area = Eigen::AlignedBox2d(Vector2d(0.5, -1), Vector2d(1, 1));  // bare table only
  EXPECT_TRUE(weft::engine::table_contour(frame, table, down, params).empty());
}

// Cloth lying flat (2 mm, under any height threshold) is found by a mask made otherwise (colour): C_g is
// that mask's border on the table, where pixels without depth are left out; a mask of the wrong size is an
// error, an empty one gives no contour.
TEST(TableContour, AMaskGivesTheContourOfClothTooFlatForDepth) {
  weft::engine::DepthFrame frame;
  frame.camera = weft::CameraIntrinsics{100, 100, 63.5, 31.5, 128, 64};
  frame.depth = weft::Image<std::uint16_t>(128, 64, 1);
  weft::Image<std::uint8_t> mask(128, 64, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 128; ++x) {
      const bool cloth = x >= 60 && x <= 100 && y >= 10 && y <= 40;
      frame.depth.at(x, y) = cloth ? 998 : 1000;
      mask.at(x, y) = cloth ? 255 : 0;
    }
  }
  frame.depth.at(60, 10) = 0;  // a border pixel the sensor did not measure
  const weft::engine::TablePlane table{0, 0, -1, 1.0f, 128 * 64};
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  down.translation() = Eigen::Vector3d(0, 0, 1);
  EXPECT_TRUE(weft::engine::table_contour(frame, table, down).empty());  // 2 mm is under the 6 mm threshold
  const Contour2 c = weft::engine::mask_contour(mask.view(), weft::engine::to_cloud(frame), down, 40);
  ASSERT_EQ(c.size(), 40u);
  // Pixels 60…100 and 10…40 at 0.998 m through fx = fy = 100 (cx 63.5, cy 31.5), image y = world −y; the
  // cloud is float, so within a micrometre.
  for (const auto& p : c) {
    EXPECT_TRUE(p.allFinite());
    EXPECT_GE(p.x(), (60 - 63.5) * 0.00998 - 1e-6);
    EXPECT_LE(p.x(), (100 - 63.5) * 0.00998 + 1e-6);
    EXPECT_GE(p.y(), -(40 - 31.5) * 0.00998 - 1e-6);
    EXPECT_LE(p.y(), -(10 - 31.5) * 0.00998 + 1e-6);
  }
  double twice_area = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    twice_area += c[i].x() * c[(i + 1) % 40].y() - c[(i + 1) % 40].x() * c[i].y();
  EXPECT_GT(twice_area, 0);  // counter-clockwise
  EXPECT_THROW(
      weft::engine::mask_contour(weft::Image<std::uint8_t>(64, 64, 1).view(), weft::engine::to_cloud(frame), down, 40),
      weft::Error);
  EXPECT_TRUE(
      weft::engine::mask_contour(weft::Image<std::uint8_t>(128, 64, 1).view(), weft::engine::to_cloud(frame), down, 40)
          .empty());
}

TEST(SpreadingPlan, BadInputIsAnError) {
  const Contour2 line = {{0, 0}, {1, 0}};
  EXPECT_THROW(weft::engine::idsc(line), weft::Error);
  EXPECT_THROW(weft::engine::resample_closed({{0, 0}, {0, 0}, {0, 0}}, 10), weft::Error);
  EXPECT_THROW(weft::engine::idsc({{0, 0}, {1, 0}, {NAN, 1}}), weft::Error);
  const auto a = weft::engine::idsc(weft::engine::resample_closed(towel_corners(), 40));
  weft::engine::IdscParams coarse;
  coarse.angle_bins = 6;
  const auto b = weft::engine::idsc(weft::engine::resample_closed(towel_corners(), 40), coarse);
  EXPECT_THROW(weft::engine::match_contours(a, b), weft::Error);
  weft::engine::Deformation none;
  EXPECT_THROW(weft::engine::spreading_stroke(none, {0, 0}, 0.1), weft::Error);
  weft::engine::DeformationParams even;
  even.window = 10;
  const Contour2 c = weft::engine::resample_closed(towel_corners(), 40);
  EXPECT_THROW(weft::engine::largest_deformation(c, c, even), weft::Error);
}

}  // namespace
