// Polygonal garment models (seed 002 §VI-B, Fig. 10): a garment type's landmark vertices in order round its
// spread contour, with a normal distribution of the inner angle at each vertex and of the relative length
// (to the perimeter) of each edge. The paper learns them by maximum likelihood from annotated images; weft
// has none, so each mean comes from a hand-drawn mean shape of the type and the deviations are stated here.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace weft::folding {

struct PolygonModel {
  std::string garment;                    // "towel", "tshirt", "shirt", "shorts", "trousers", or a folded one
  std::vector<std::string> vertex_names;  // w_1 … w_M
  std::vector<Eigen::Vector2d> shape;     // the mean shape, counter-clockwise (x right, y up), metres
  std::vector<double> angle_mean_rad;     // μ_m: inner angle at w_m
  std::vector<double> angle_sd_rad;       // σ_m
  std::vector<double> length_mean;        // ν_m: |w_m w_{m+1}| over the perimeter
  std::vector<double> length_sd;          // τ_m

  int vertices() const { return static_cast<int>(shape.size()); }
};

// The inner angle at `at` of a counter-clockwise polygon whose neighbours there are `previous` and `next`,
// in [0, 2π): π/2 at a convex right-angled corner, above π at a reflex one (an armpit, a crotch).
double inner_angle(const Eigen::Vector2d& previous, const Eigen::Vector2d& at, const Eigen::Vector2d& next);

// A model whose means are those of `shape` (counter-clockwise, at least 3 vertices) with the same deviation
// for every angle and, for the lengths, `length_sd_share` of each mean. Throws weft::Error for a shape that
// is not a counter-clockwise polygon of distinct points, or for non-positive deviations.
PolygonModel model_from_shape(const std::string& garment, const std::vector<std::string>& vertex_names,
                              const std::vector<Eigen::Vector2d>& shape, double angle_sd_rad, double length_sd_share);

// The spread model of a garment type of the forest's classes: towel (4 corners), tshirt (10: bottom
// corners, armpits, sleeve ends, shoulders), shirt (the same with long sleeves), shorts and trousers (7:
// leg ends, crotch, waist corners). Throws weft::Error for another type.
PolygonModel polygon_model(const std::string& garment_type);

// Signed area (positive counter-clockwise).
double signed_area(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace weft::folding
