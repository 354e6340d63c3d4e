// Folding pose estimation (seed 002 §VI): Moore contours, the polyline approximation, the polygon models,
// Algorithm 3's model fit on synthetic contours of known models (vertices recovered within a bound), the
// fold geometry and the colour segmentation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "weft/core/error.hpp"
#include "weft/engine/folding/fold_geometry.hpp"
#include "weft/engine/folding/fold_plan.hpp"
#include "weft/engine/folding/garment_segmentation.hpp"
#include "weft/engine/folding/model_fit.hpp"
#include "weft/engine/folding/moore_contour.hpp"
#include "weft/engine/folding/polygon_model.hpp"
#include "weft/engine/folding/polyline_approximation.hpp"
#include "weft/engine/tasks/robot_loop.hpp"

namespace weft::folding {
namespace {

Image<std::uint8_t> rectangle_mask(int w, int h, int x0, int y0, int x1, int y1) {
  Image<std::uint8_t> mask(w, h, 1, 0);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) mask.at(x, y) = 255;
  }
  return mask;
}

TEST(MooreContour, TracesARectanglesBorderOnceClockwise) {
  Image<std::uint8_t> mask = rectangle_mask(40, 30, 5, 7, 24, 19);
  mask.at(12, 12) = 0;    // a hole: ignored
  mask.at(35, 25) = 255;  // a smaller region: ignored
  const std::vector<contour::Pixel> border = moore_contour(mask.view());
  ASSERT_EQ(border.size(), 2u * (20 + 13) - 4);  // every border pixel of a 20 × 13 rectangle, once
  EXPECT_EQ(border[0], (contour::Pixel{5, 7}));
  EXPECT_EQ(border[1], (contour::Pixel{6, 7}));  // along the top row first: clockwise on the screen
  for (std::size_t i = 0; i < border.size(); ++i) {
    const contour::Pixel a = border[i], b = border[(i + 1) % border.size()];
    EXPECT_LE(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)), 1);  // 8-connected and closed
    EXPECT_TRUE(a.x == 5 || a.x == 24 || a.y == 7 || a.y == 19);
  }
}

TEST(MooreContour, ClosesAroundAOnePixelWideLineAndASinglePixel) {
  Image<std::uint8_t> line = rectangle_mask(10, 5, 2, 2, 6, 2);
  EXPECT_EQ(moore_contour(line.view()).size(), 8u);  // out along the line and back: inner pixels twice
  Image<std::uint8_t> dot = rectangle_mask(5, 5, 2, 2, 2, 2);
  EXPECT_EQ(moore_contour(dot.view()).size(), 1u);
  Image<std::uint8_t> none(5, 5, 1, 0);
  EXPECT_TRUE(moore_contour(none.view()).empty());
}

std::vector<Eigen::Vector2d> densify(const std::vector<Eigen::Vector2d>& polygon, double step_m) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int s = 0; s < steps; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / steps));
  }
  return out;
}

TEST(PolylineApproximation, FindsARectanglesCornersAndIsSeeded) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {0.5, 0}, {0.5, 0.3}, {0, 0.3}};
  const std::vector<Eigen::Vector2d> contour = densify(square, 0.005);  // 320 points: not subsampled
  PolylineParams params;
  params.points = 4;
  const std::vector<int> corners = approximate_polygon(contour, params);
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_LT(approximation_error(contour, corners), 1e-12);
  for (const auto& c : square) {
    double nearest = INFINITY;
    for (int i : corners) nearest = std::min(nearest, (contour[static_cast<std::size_t>(i)] - c).norm());
    EXPECT_LT(nearest, 1e-12);
  }
  params.points = 20;
  EXPECT_EQ(approximate_polygon(contour, params), approximate_polygon(contour, params));
  params.points = 2;
  EXPECT_THROW(approximate_polygon(contour, params), Error);
}

TEST(PolygonModel, InnerAnglesOfConvexAndReflexCorners) {
  EXPECT_NEAR(inner_angle({0, 1}, {0, 0}, {1, 0}), std::numbers::pi / 2, 1e-12);  // a counter-clockwise square's corner
  EXPECT_NEAR(inner_angle({1, 0}, {0, 0}, {0, 1}), 3 * std::numbers::pi / 2, 1e-12);  // the same corner seen clockwise
  for (const char* type : {"towel", "tshirt", "shirt", "shorts", "trousers"}) {
    const PolygonModel m = polygon_model(type);
    double sum = 0, lengths = 0;
    for (int v = 0; v < m.vertices(); ++v)
      sum += m.angle_mean_rad[static_cast<std::size_t>(v)], lengths += m.length_mean[static_cast<std::size_t>(v)];
    EXPECT_NEAR(sum, (m.vertices() - 2) * std::numbers::pi, 1e-9) << type;  // a simple polygon's inner angles
    EXPECT_NEAR(lengths, 1.0, 1e-12) << type;
  }
  EXPECT_THROW(polygon_model("cap"), Error);
  EXPECT_THROW(model_from_shape("cw", {"a", "b", "c"}, {{0, 0}, {0, 1}, {1, 0}}, 0.1, 0.1), Error);
}

// A model's mean shape, deformed (each vertex moved up to `jitter_m`), turned, scaled and shifted, then
// traced as a noisy dense contour and simplified to N = 20 points as the perception does.
struct Synthetic {
  std::vector<Eigen::Vector2d> truth;   // where the model's vertices are
  std::vector<Eigen::Vector2d> points;  // the simplified contour
};

Synthetic synthetic_contour(const PolygonModel& model, std::uint64_t seed, double jitter_m, double noise_m) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::Rotation2Dd turn(std::numbers::pi * unit(random));
  const double scale = 1 + 0.1 * unit(random);
  const Eigen::Vector2d shift(0.3 * unit(random), 0.3 * unit(random));
  Synthetic s;
  for (const auto& v : model.shape)
    s.truth.push_back(turn * (scale * v + jitter_m * Eigen::Vector2d(unit(random), unit(random))) + shift);
  std::vector<Eigen::Vector2d> dense = densify(s.truth, 0.003);
  std::normal_distribution<double> noise(0, noise_m);
  for (auto& p : dense) p += Eigen::Vector2d(noise(random), noise(random));
  const int cut = static_cast<int>(random() % dense.size());  // the contour starts anywhere
  std::rotate(dense.begin(), dense.begin() + cut, dense.end());
  PolylineParams params;
  params.seed = seed;
  for (int i : approximate_polygon(dense, params)) s.points.push_back(dense[static_cast<std::size_t>(i)]);
  return s;
}

// The largest displacement of `fit` from `truth` under the model's own symmetries: a towel's rectangle is
// the same after a half turn, so its vertices may come back shifted by two.
double displacement(const ModelFit& fit, const std::vector<Eigen::Vector2d>& truth, bool half_turn, double* mean) {
  const std::size_t m = truth.size();
  double best = INFINITY;
  for (std::size_t shift : {std::size_t{0}, m / 2}) {
    if (shift != 0 && !half_turn) continue;
    double worst = 0, sum = 0;
    for (std::size_t v = 0; v < m; ++v) {
      const double d = (fit.vertices[v] - truth[(v + shift) % m]).norm();
      worst = std::max(worst, d), sum += d;
    }
    if (worst < best) best = worst, *mean = sum / static_cast<double>(m);
  }
  return best;
}

// Bounds: mean displacement under 1.1 cm (what seed 002 Table II reports on real garments) and every vertex
// within 3 cm, on contours with 2 mm noise and 1.5 cm vertex jitter simplified to 20 points.
TEST(ModelFit, RecoversTheVerticesOfSyntheticContoursOfEveryModel) {
  for (const char* type : {"towel", "tshirt", "shirt", "shorts", "trousers"}) {
    const PolygonModel model = polygon_model(type);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Synthetic s = synthetic_contour(model, seed, 0.015, 0.002);
      const ModelFit fit = fit_model(s.points, model);
      ASSERT_EQ(fit.vertices.size(), model.shape.size());
      double mean = 0;
      EXPECT_LT(displacement(fit, s.truth, std::string(type) == "towel", &mean), 0.03) << type << " seed " << seed;
      EXPECT_LT(mean, 0.011) << type << " seed " << seed;
      for (std::size_t v = 1; v < fit.point_of_vertex.size(); ++v) {  // the mapping keeps the contour's order
        EXPECT_NE(fit.point_of_vertex[v], fit.point_of_vertex[v - 1]);
      }
    }
  }
}

TEST(ModelFit, RejectsTooFewPointsAndClockwiseContours) {
  const PolygonModel towel = polygon_model("towel");
  EXPECT_THROW(fit_model({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, towel), Error);  // N = M
  std::vector<Eigen::Vector2d> cw = densify({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0.2);
  EXPECT_THROW(fit_model(cw, towel), Error);
  std::reverse(cw.begin(), cw.end());
  EXPECT_NO_THROW(fit_model(cw, towel));
}

TEST(FoldGeometry, AFoldInHalfPredictsHalfTheTowelAndGraspsItsFarCorners) {
  const std::vector<Eigen::Vector2d> towel = {{0, 0}, {0.4, 0}, {0.4, 0.6}, {0, 0.6}};
  const FoldLine line{{0.2, 0.3}, {1, 0}, {0.2, 0.6}};
  const std::vector<Eigen::Vector2d> folded = fold_polygon(towel, line);
  EXPECT_NEAR(signed_area(folded), 0.4 * 0.3, 0.4 * 0.3 * 0.03);
  for (const auto& p : folded) EXPECT_LE(p.y(), 0.3 + 0.005);
  std::vector<Eigen::Vector2d> grasps = fold_grasps(towel, line);
  ASSERT_EQ(grasps.size(), 2u);
  std::sort(grasps.begin(), grasps.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  EXPECT_NEAR((grasps[0] - Eigen::Vector2d(0, 0.6)).norm(), 0, 1e-12);
  EXPECT_NEAR((grasps[1] - Eigen::Vector2d(0.4, 0.6)).norm(), 0, 1e-12);
  EXPECT_NEAR((mirror(line, grasps[0]) - Eigen::Vector2d(0, 0)).norm(), 0, 1e-12);
}

// A side fold's flap is the sleeve and the body strip down to the hem: grasping the sleeve's two outer
// corners would leave the hem corner to be dragged; the grasps hold the sleeve's end and the hem corner.
TEST(FoldGeometry, AT_ShirtsSideFoldGraspsItsSleeveEndAndItsHemCorner) {
  const PolygonModel model = polygon_model("tshirt");
  ModelFit fit;
  fit.vertices = model.shape;
  const FoldLine side = fold_lines(model, fit).front();
  const auto vertex = [&](const std::string& name) {
    return model.shape[static_cast<std::size_t>(std::find(model.vertex_names.begin(), model.vertex_names.end(), name) -
                                                model.vertex_names.begin())];
  };
  const std::vector<Eigen::Vector2d> grasps = fold_grasps(model.shape, side);
  ASSERT_EQ(grasps.size(), 2u);
  const bool sleeve_first = (grasps[0] - vertex("sleeve_left_outer")).norm() < 1e-12;
  EXPECT_NEAR((grasps[sleeve_first ? 0 : 1] - vertex("sleeve_left_outer")).norm(), 0, 1e-12);
  EXPECT_NEAR((grasps[sleeve_first ? 1 : 0] - vertex("bottom_left")).norm(), 0, 1e-12);
}

TEST(FoldPlan, ATShirtsSidesThenBottomFoldToAQuarterOfItsWidth) {
  const PolygonModel model = polygon_model("tshirt");
  ModelFit fit;
  fit.vertices = model.shape;
  const std::vector<FoldLine> lines = fold_lines(model, fit);
  ASSERT_EQ(lines.size(), 3u);
  std::vector<Eigen::Vector2d> shape = model.shape;
  for (const FoldLine& line : lines) shape = fold_polygon(shape, line);
  Eigen::Vector2d lo = shape[0], hi = shape[0];
  for (const auto& p : shape) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // The middle half of the 0.48 m body, with the right sleeve's end 6 cm past the left fold (it was laid
  // over the left side, whose sleeve lies beneath).
  EXPECT_NEAR(hi.x() - lo.x(), 0.30, 0.01);
  EXPECT_NEAR(hi.y() - lo.y(), 0.36, 0.02);  // half its 0.72 m length
}

TEST(FoldPlan, EveryTypeHasTheFoldCountOfSectionVIIB) {
  for (const char* type : {"towel", "tshirt", "shirt", "shorts", "trousers"}) {
    const PolygonModel model = polygon_model(type);
    ModelFit fit;
    fit.vertices = model.shape;
    EXPECT_EQ(static_cast<int>(fold_lines(model, fit).size()), engine::folds_for(type)) << type;
  }
}

TEST(GarmentSegmentation, SeparatesAGarmentFromANoisyTable) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0, 4);
  const int w = 120, h = 90;
  Image<std::uint8_t> rgb(w, h, 3);
  const auto inside = [](int x, int y) { return x >= 30 && x < 90 && y >= 20 && y < 70 && !(x > 60 && y > 50); };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double base[3] = {140, 107, 76};  // a wooden table
      const double cloth[3] = {90, 160, 110};
      for (int c = 0; c < 3; ++c) {
        rgb.at(x, y, c) =
            static_cast<std::uint8_t>(std::clamp((inside(x, y) ? cloth[c] : base[c]) + noise(random), 0.0, 255.0));
      }
    }
  }
  Image<std::uint8_t> table(w, h, 1, 0), everywhere(w, h, 1, 255);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) table.at(x, y) = inside(x, y) ? 0 : 255;
  }
  const ColourMixture mixture = train_colour_mixture(rgb.view(), table.view());
  const Image<std::uint8_t> mask = segment_garment(rgb.view(), everywhere.view(), mixture);
  int wrong = 0, cloth = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) wrong += (mask.at(x, y) != 0) != inside(x, y), cloth += inside(x, y);
  }
  EXPECT_LT(wrong, cloth / 100);
  const Image<std::uint8_t> small(10, 10, 3);
  EXPECT_THROW(segment_garment(small.view(), everywhere.view(), mixture), Error);
}

}  // namespace
}  // namespace weft::folding
