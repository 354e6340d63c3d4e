// Seed 002 §V, Algorithm 2 (contour based spreading): the laid garment's contour C_g against its type's
// template C_t by IDSC matching, the similarity transform, the largest deformation window and the stroke
// of eqs. (8)–(10), or no stroke when the garment is spread enough.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "weft/engine/spreading/contour_alignment.hpp"
#include "weft/engine/spreading/contour_matching.hpp"
#include "weft/engine/spreading/deformation_windows.hpp"
#include "weft/engine/spreading/idsc.hpp"
#include "weft/engine/spreading/spreading_stroke.hpp"

namespace weft::engine {

struct SpreadingParams {
  IdscParams idsc;
  ContourMatchParams matching;
  SimilarityParams similarity;
  DeformationParams deformation;
  double hold_distance_m = 0.15;  // d_h: a gripper and a brush side by side fit in 15 cm
};

struct SpreadingPlan {
  ContourMatch match;
  Eigen::Affine2d transform = Eigen::Affine2d::Identity();  // T_s: template → table
  Contour2 aligned;                                         // C_s at each garment point's partner: T_s{C_t[partner[i]]}
  Eigen::Vector2d garment_centroid{0, 0};                   // p_g
  Deformation deformation;
  std::optional<SpreadingStroke> stroke;   // none: not deformed beyond d_thresh (Algorithm 2's NaN)
  std::map<std::string, double> stage_ms;  // wall time of its steps: "idsc", "matching", "deformation"
};

// Both contours closed and counter-clockwise (table_contour's output), in metres; the template in any pose
// and scale. Throws weft::Error as its steps do.
SpreadingPlan plan_spreading(const Contour2& garment, const Contour2& templ, const SpreadingParams& params = {});

}  // namespace weft::engine
